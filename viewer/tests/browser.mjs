// Headless Chromium for the viewer tests: Debian's `chromium` (or $CHROMIUM) driven by
// playwright-core, with the flags this machine class needs (no sandbox as root, no background
// networking on a closed network, SwiftShader for WebGL without a GPU).
import { chromium } from "playwright-core";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

export async function launch() {
  const userDataDir = mkdtempSync(join(tmpdir(), "oxotica-chromium-"));
  return chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    viewport: { width: Number(process.env.VIEWPORT_WIDTH || 1200), height: Number(process.env.VIEWPORT_HEIGHT || 800) },
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      // A foreign site's name that resolves to this machine (DNS rebinding, cross-site pages).
      "--host-resolver-rules=MAP evil.example 127.0.0.1",
    ],
  });
}

/// A page that records console errors and page errors into `page.problems`.
export async function openPage(context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on("console", (m) => m.type() === "error" && page.problems.push(`console: ${m.text()}`));
  page.on("pageerror", (e) => page.problems.push(`page error: ${e.message}`));
  await page.goto(url);
  return page;
}
