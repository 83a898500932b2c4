//! Self-contained viewer pages: `web/page.html` with the bundled script and a run file inline.

use oxotica_experiments::run_file::RunFile;

/// The page template (`{{TITLE}}`, `{{MODE}}`, `{{RUN_JSON}}`, `{{SCRIPT}}`).
const TEMPLATE: &str = include_str!("../web/page.html");
/// three.js and the viewer's code, one minified script (`npm run build` in `viewer/`).
const SCRIPT: &str = include_str!("../web/dist/viewer.js");

/// Whether the page replays its runs or drives a live session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PageMode {
    Replay,
    Live,
}

/// The HTML page showing `run`.
pub fn html(run: &RunFile, mode: PageMode) -> Result<String, serde_json::Error> {
    let json = serde_json::to_string(run)?;
    let title = escape_html(&run.title);
    // `<` only occurs inside JSON strings, where `\u003c` means the same; so the data can
    // never close its <script> element.
    let json = json.replace('<', "\\u003c");
    let mode = match mode {
        PageMode::Replay => "replay",
        PageMode::Live => "live",
    };
    // The placeholders are the template's own: a value is never searched for more of them.
    let mut page = String::with_capacity(TEMPLATE.len() + SCRIPT.len() + json.len());
    let mut rest = TEMPLATE;
    while let Some(start) = rest.find("{{") {
        let end = start + rest[start..].find("}}").expect("the template's placeholders are closed");
        page.push_str(&rest[..start]);
        page.push_str(match &rest[start + 2..end] {
            "TITLE" => &title,
            "MODE" => mode,
            "RUN_JSON" => &json,
            "SCRIPT" => SCRIPT,
            other => panic!("unknown placeholder {other} in web/page.html"),
        });
        rest = &rest[end + 2..];
    }
    page.push_str(rest);
    Ok(page)
}

/// Reads a run file's text, checks it and writes its replay page to `out`; errors name the
/// run file or the page.
pub fn write_page(run_file: &std::path::Path, out: &std::path::Path) -> anyhow::Result<()> {
    let text = oxotica_core::files::read_text(run_file)
        .map_err(|e| anyhow::anyhow!("cannot read run file '{}': {e}", run_file.display()))?;
    let run = RunFile::from_json(&text).map_err(|e| anyhow::anyhow!("'{}': {e}", run_file.display()))?;
    write_run_page(&run, out)
}

/// Writes the replay page of `run` to `out`, creating its folder.
pub fn write_run_page(run: &RunFile, out: &std::path::Path) -> anyhow::Result<()> {
    if let Some(folder) = out.parent().filter(|f| !f.as_os_str().is_empty()) {
        std::fs::create_dir_all(folder).map_err(|e| anyhow::anyhow!("cannot create '{}': {e}", folder.display()))?;
    }
    oxotica_core::files::write_atomically(out, html(run, PageMode::Replay)?.as_bytes())
        .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", out.display()))
}

/// Writes a run file (`path`, JSON) and its replay page beside it (the same name with
/// `.html`), creating the folder; returns the page's path.
pub fn write_run_file(run: &RunFile, path: &std::path::Path) -> anyhow::Result<std::path::PathBuf> {
    let page = path.with_extension("html");
    if page == path {
        anyhow::bail!("'{}': give the run file a .json name (its page goes beside it as .html)", path.display());
    }
    write_run_page(run, &page)?;
    oxotica_core::files::write_atomically(path, serde_json::to_string(run)?.as_bytes())
        .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))?;
    Ok(page)
}

fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_script_cannot_end_its_element_early() {
        assert!(!SCRIPT.contains("</script"), "the bundle must not contain </script");
    }

    #[test]
    fn a_hostile_title_stays_text_and_the_run_round_trips() {
        let robot = oxotica_core::Robot::from_urdf_file("../configs/robots/planar_3link.urdf").expect("the robot");
        let title = "</script><script>alert(1)</script> {{SCRIPT}}";
        let mut run = RunFile::new("solve", title, 50.0, &robot, &oxotica_core::Scene::new());
        run.runs.push(oxotica_experiments::run_file::RunView {
            name: "start".into(),
            cycles: vec![oxotica_experiments::run_file::CycleView {
                t: 0,
                x: vec![0.0; robot.dof()],
                human: None,
                target: None,
                reached: None,
                moved: Vec::new(),
                events: Vec::new(),
                cycle_us: 0.0,
            }],
            metrics: serde_json::Value::Null,
        });
        let page = html(&run, PageMode::Replay).expect("a page");
        // Only the page's own two script elements close.
        assert_eq!(page.matches("</script>").count(), 2);
        assert!(page.contains("<title>&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; {{SCRIPT}}</title>"));
        let start = page.find(r#"id="oxotica-run">"#).expect("the data element") + r#"id="oxotica-run">"#.len();
        let end = start + page[start..].find("</script>").expect("closed");
        let back = RunFile::from_json(&page[start..end]).expect("the embedded run file reads back");
        assert_eq!(back.title, title);
        assert_eq!(back.robot.joints.len(), robot.model().joints().len());
        assert!(page.contains(r#"data-mode="replay""#));
    }
}
