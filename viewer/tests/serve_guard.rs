//! `oxotica serve` end to end over raw HTTP: a foreign Host is refused (DNS rebinding), a
//! handshake from a foreign Origin or without the page's session cookie is refused (cross-site
//! WebSocket hijacking), the page's own handshake is accepted, and past the connection limit
//! the server answers 503 while the session goes on and its recording is written. Under
//! shortened limits: a connection that sends nothing is closed after the handshake timeout, a
//! socket that floods is told why and closed, and with more idle connections open than the
//! server holds the loop keeps its rate and the recording is written.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::Path;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use oxotica_viewer::connection::ServeLimits;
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
        limits: ServeLimits::default(),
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

/// The session's cookie, from the page served at `own`.
fn session_cookie(address: SocketAddr, own: &str) -> String {
    let page = get_page(address, own);
    let set_cookie = page.lines().find(|l| l.to_ascii_lowercase().starts_with("set-cookie:")).expect("a cookie");
    let token = set_cookie.split_once(&format!("{COOKIE}=")).unwrap().1.split(';').next().unwrap();
    format!("{COOKIE}={token}")
}

/// A masked client text frame (RFC 6455 5.2; every client frame is masked).
fn text_frame(text: &str) -> Vec<u8> {
    let mask = [0x12u8, 0x34, 0x56, 0x78];
    assert!(text.len() < 126);
    let mut frame = vec![0x81, 0x80 | text.len() as u8];
    frame.extend_from_slice(&mask);
    frame.extend(text.bytes().enumerate().map(|(i, b)| b ^ mask[i % 4]));
    frame
}

/// Reads until the peer closes (or `limit` passes); what it sent, and whether it closed.
fn read_to_close(stream: &mut TcpStream, limit: Duration) -> (String, bool) {
    stream.set_read_timeout(Some(Duration::from_millis(200))).unwrap();
    let start = Instant::now();
    let (mut text, mut buffer) = (String::new(), vec![0u8; 1 << 16]);
    while start.elapsed() < limit {
        match stream.read(&mut buffer) {
            Ok(0) => return (text, true),
            Ok(n) => text.push_str(&String::from_utf8_lossy(&buffer[..n])),
            Err(e) if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => {}
            Err(_) => return (text, true), // reset
        }
    }
    (text, false)
}

#[test]
fn no_client_can_hold_the_server_or_flood_the_loop() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = std::env::temp_dir().join(format!("oxotica-serve-limits-{}", std::process::id()));
    let limits = ServeLimits {
        connections: 12,
        handshake: Duration::from_secs(1),
        idle: Duration::from_secs(2),
        messages_per_second: 50.0,
    };
    let seconds = 8.0;
    let options = ServeOptions {
        scenario: root.join("configs/scenarios/spray.yaml"),
        bind: "127.0.0.1:0".parse().unwrap(),
        out: out.clone(),
        mode: None,
        seconds: Some(seconds),
        allow_hosts: Vec::new(),
        limits: limits.clone(),
    };
    let (bound, address) = mpsc::channel();
    let session = std::thread::spawn(move || serve(&options, &mut |a| bound.send(a).unwrap()));
    let address = address.recv_timeout(Duration::from_secs(60)).expect("the server comes up");
    let own = format!("127.0.0.1:{}", address.port());
    let cookie = session_cookie(address, &own);

    // A connection that never sends its request is closed after the handshake timeout.
    let mut silent = TcpStream::connect(address).unwrap();
    let opened = Instant::now();
    let (_, closed) = read_to_close(&mut silent, Duration::from_secs(5));
    assert!(closed, "a silent connection stays open");
    assert!(opened.elapsed() >= Duration::from_millis(900), "closed before its timeout: {:?}", opened.elapsed());

    // A socket that floods past its allowance is told why and closed.
    let (mut flood, response) = handshake(address, &own, &format!("http://{own}"), &cookie);
    assert_eq!(status(&response), 101, "{response}");
    let reset = text_frame(r#"{"type":"velocity","value":[0,0]}"#);
    for _ in 0..400 {
        if flood.write_all(&reset).is_err() {
            break;
        }
    }
    let (said, closed) = read_to_close(&mut flood, Duration::from_secs(5));
    assert!(closed && said.contains("messages a second"), "closed {closed}: {said}");

    // Twice the connections the server holds, all silent: the loop keeps its rate, the
    // page is still served once the silent ones time out, and the recording is written.
    let crowd: Vec<TcpStream> = (0..2 * limits.connections).map(|_| TcpStream::connect(address).unwrap()).collect();
    let page = get_page(address, &own);
    assert_eq!(status(&page), 200, "{}", &page[..page.len().min(300)]);
    drop(crowd);
    let summary = session.join().unwrap().expect("the session ends cleanly");
    let expected = summary.rate * (seconds - 2.0);
    assert!(summary.cycles as f64 >= expected, "{} cycles at {} Hz in {seconds} s", summary.cycles, summary.rate);
    assert!(summary.run_file.exists(), "{summary:?}");
    std::fs::remove_dir_all(&out).unwrap();
}
