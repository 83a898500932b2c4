//! `oxotica serve` end to end over raw HTTP: a foreign Host is refused (DNS rebinding), a
//! handshake from a foreign Origin or without the page's session cookie is refused (cross-site
//! WebSocket hijacking), the page's own handshake is accepted, and past the connection limit
//! the server answers 503 while the session goes on and its recording is written.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

use oxotica_viewer::guard::{COOKIE, MAX_CONNECTIONS};
use oxotica_viewer::serve::{ServeOptions, serve};

/// Sends `request` and returns the connection and what came back first.
fn exchange(address: SocketAddr, request: &str) -> (TcpStream, String) {
    let mut stream = TcpStream::connect(address).unwrap();
    stream.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
    stream.write_all(request.as_bytes()).unwrap();
    let mut buffer = vec![0u8; 1 << 16];
    let mut text = String::new();
    // The head, and for a page its body's start: enough to read the status and the cookie.
    while !text.contains("\r\n\r\n") {
        match stream.read(&mut buffer) {
            Ok(0) | Err(_) => break,
            Ok(n) => text.push_str(&String::from_utf8_lossy(&buffer[..n])),
        }
    }
    (stream, text)
}

fn status(response: &str) -> u16 {
    response.split_whitespace().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0)
}

fn get_page(address: SocketAddr, host: &str) -> String {
    exchange(address, &format!("GET / HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n")).1
}

fn handshake(address: SocketAddr, host: &str, origin: &str, cookie: &str) -> (TcpStream, String) {
    let request = format!(
        "GET /ws HTTP/1.1\r\nHost: {host}\r\nOrigin: {origin}\r\nCookie: {cookie}\r\nConnection: Upgrade\r\n\
         Upgrade: websocket\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n"
    );
    exchange(address, &request)
}

#[test]
fn only_the_page_it_served_drives_the_session() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = std::env::temp_dir().join(format!("oxotica-serve-guard-{}", std::process::id()));
    let options = ServeOptions {
        scenario: root.join("configs/scenarios/spray.yaml"),
        bind: "127.0.0.1:0".parse().unwrap(),
        out: out.clone(),
        mode: None,
        seconds: Some(6.0),
        allow_hosts: Vec::new(),
    };
    let (bound, address) = mpsc::channel();
    let session = std::thread::spawn(move || serve(&options, &mut |a| bound.send(a).unwrap()));
    let address = address.recv_timeout(Duration::from_secs(60)).expect("the server comes up");
    let own = format!("127.0.0.1:{}", address.port());

    // DNS rebinding: a page under a foreign name that resolves here sends that name.
    let foreign = get_page(address, &format!("evil.example:{}", address.port()));
    assert_eq!(status(&foreign), 403, "{foreign}");
    // The page, with the session's cookie.
    let page = get_page(address, &own);
    assert_eq!(status(&page), 200, "{}", &page[..page.len().min(300)]);
    let set_cookie = page.lines().find(|l| l.to_ascii_lowercase().starts_with("set-cookie:")).expect("a cookie");
    assert!(set_cookie.contains("SameSite=Strict") && set_cookie.contains("HttpOnly"), "{set_cookie}");
    let token = set_cookie.split_once(&format!("{COOKIE}=")).unwrap().1.split(';').next().unwrap().to_string();
    let cookie = format!("{COOKIE}={token}");
    let origin = format!("http://{own}");

    // Cross-site WebSocket hijacking: another site's page, or no token.
    assert_eq!(status(&handshake(address, &own, "http://evil.example", &cookie).1), 403);
    assert_eq!(status(&handshake(address, &own, &origin, "other=1").1), 403);
    assert_eq!(status(&handshake(address, &format!("evil.example:{}", address.port()), &origin, &cookie).1), 403);
    // The page's own handshakes, up to the limit; then 503, the open ones kept.
    let mut open = Vec::new();
    for _ in 0..MAX_CONNECTIONS {
        let (stream, response) = handshake(address, &own, &origin, &cookie);
        assert_eq!(status(&response), 101, "{response}");
        open.push(stream);
    }
    assert_eq!(status(&handshake(address, &own, &origin, &cookie).1), 503);
    drop(open);

    // The session ends on time and writes its recording.
    let summary = session.join().unwrap().expect("the session ends cleanly");
    assert!(summary.cycles > 0 && summary.run_file.exists(), "{summary:?}");
    std::fs::remove_dir_all(&out).unwrap();
}
