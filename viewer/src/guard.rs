//! Who may reach `oxotica serve`: only the page it served, on a name that is this server.
//!
//! - **Host** (DNS rebinding): every request names this server in its `Host` header: the
//!   loopback names with the bound port, the bound address itself, or a name the user allowed
//!   (`--allow-host`). A foreign page whose own name resolves to 127.0.0.1 sends its own name,
//!   and is refused.
//! - **Origin** (cross-site WebSocket hijacking): a browser sends the page's origin with every
//!   WebSocket handshake; the socket accepts `http://<an allowed host>` only (a client that is
//!   not a browser sends none, and then has to show the session's token like the page does).
//! - **The session's token**: the page is served with a random per-session cookie
//!   (`SameSite=Strict`, `HttpOnly`); the socket wants it back. A browser does not send a
//!   strict cookie with a handshake another site starts, and no other site can read it.
//! - **A connection limit**: at most [`MAX_CONNECTIONS`] sockets at once, so idle connections
//!   cannot exhaust the process's descriptors (and with them the recording at the end).

use std::collections::hash_map::RandomState;
use std::hash::{BuildHasher, Hasher};
use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The most WebSocket connections at once (a person's page or two, a few viewers).
pub const MAX_CONNECTIONS: usize = 8;

/// The cookie the page is served with and the socket asks for.
pub const COOKIE: &str = "oxotica_session";

/// Why a request was refused: its HTTP status and the reason given.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Refusal {
    pub status: u16,
    pub why: String,
}

fn refuse(status: u16, why: String) -> Refusal {
    Refusal { status, why }
}

/// The names a request may give as its `Host`, and the session's token.
pub struct Guard {
    hosts: Vec<String>,
    token: String,
    connections: Arc<AtomicUsize>,
}

/// One admitted connection; its slot is given back when it is dropped.
pub struct Admitted(Arc<AtomicUsize>);

impl Drop for Admitted {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

impl Guard {
    /// The guard of a server bound at `bound`, also answering to `allowed` (`name` or
    /// `name:port`; a bare name takes the bound port).
    pub fn new(bound: SocketAddr, allowed: &[String]) -> Self {
        let port = bound.port();
        let mut hosts = vec![format!("127.0.0.1:{port}"), format!("localhost:{port}"), format!("[::1]:{port}")];
        hosts.push(bound.to_string());
        for name in allowed {
            hosts.push(if name.contains(':') && !name.starts_with('[') {
                name.clone()
            } else {
                format!("{name}:{port}")
            });
        }
        Guard { hosts, token: random_token(), connections: Arc::new(AtomicUsize::new(0)) }
    }

    /// The `Set-Cookie` value the page is served with.
    pub fn cookie(&self) -> String {
        format!("{COOKIE}={}; Path=/; HttpOnly; SameSite=Strict", self.token)
    }

    /// A request's `Host` header: one of this server's names.
    pub fn check_host(&self, host: Option<&str>) -> Result<(), Refusal> {
        match host {
            Some(host) if self.hosts.iter().any(|h| h.eq_ignore_ascii_case(host)) => Ok(()),
            Some(host) => Err(refuse(
                403,
                format!(
                    "Host '{host}' is not this server ({}); start it with --allow-host to add a name",
                    self.hosts[0]
                ),
            )),
            None => Err(refuse(400, "a request must name its Host".into())),
        }
    }

    /// A WebSocket handshake: its `Host`, its `Origin` (when a browser sends one), its
    /// `Cookie` header's session token, and a free connection slot.
    pub fn admit(&self, host: Option<&str>, origin: Option<&str>, cookies: Option<&str>) -> Result<Admitted, Refusal> {
        self.check_host(host)?;
        if let Some(origin) = origin {
            let own = origin
                .strip_prefix("http://")
                .is_some_and(|name| self.hosts.iter().any(|h| h.eq_ignore_ascii_case(name)));
            if !own {
                return Err(refuse(403, format!("Origin '{origin}' is not the page this server served")));
            }
        }
        let token = cookies
            .into_iter()
            .flat_map(|header| header.split(';'))
            .filter_map(|pair| pair.trim().split_once('='))
            .find(|(name, _)| *name == COOKIE)
            .map(|(_, value)| value);
        if token != Some(self.token.as_str()) {
            return Err(refuse(403, "no session token: open the page this server serves, then connect from it".into()));
        }
        let taken = self.connections.fetch_add(1, Ordering::SeqCst);
        if taken >= MAX_CONNECTIONS {
            self.connections.fetch_sub(1, Ordering::SeqCst);
            return Err(refuse(503, format!("{MAX_CONNECTIONS} connections are open: close one first")));
        }
        Ok(Admitted(self.connections.clone()))
    }
}

/// 128 random bits as hex: two hashers keyed from the operating system's randomness (what
/// `RandomState` draws once per process) over distinct inputs.
fn random_token() -> String {
    let word = |salt: u64| {
        let mut hasher = RandomState::new().build_hasher();
        hasher.write_u64(salt);
        hasher
            .write_u128(std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos()));
        hasher.finish()
    };
    format!("{:016x}{:016x}", word(1), word(2))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn guard() -> Guard {
        Guard::new("127.0.0.1:8080".parse().unwrap(), &["robot.lab".into()])
    }

    #[test]
    fn only_this_servers_names_and_its_own_page_get_in() {
        let g = guard();
        let cookie = format!("theme=dark; {COOKIE}={}", g.token);
        for host in ["127.0.0.1:8080", "localhost:8080", "LOCALHOST:8080", "robot.lab:8080"] {
            assert!(g.check_host(Some(host)).is_ok(), "{host}");
        }
        // DNS rebinding: a foreign name pointing at loopback, or another port.
        assert_eq!(g.check_host(Some("evil.example:8080")).unwrap_err().status, 403);
        assert_eq!(g.check_host(Some("127.0.0.1:9999")).unwrap_err().status, 403);
        assert_eq!(g.check_host(None).unwrap_err().status, 400);
        // Cross-site WebSocket hijacking: a foreign Origin, or no token.
        let foreign = g.admit(Some("127.0.0.1:8080"), Some("http://evil.example"), Some(&cookie));
        assert!(foreign.err().unwrap().why.contains("Origin"));
        let tokenless = g.admit(Some("127.0.0.1:8080"), Some("http://127.0.0.1:8080"), Some("theme=dark"));
        assert!(tokenless.err().unwrap().why.contains("token"));
        let wrong = g.admit(Some("127.0.0.1:8080"), None, Some(&format!("{COOKIE}=0123")));
        assert_eq!(wrong.err().unwrap().status, 403);
        // The page's own handshake gets in, up to the limit; a slot comes back when one leaves.
        let own = |g: &Guard| g.admit(Some("localhost:8080"), Some("http://localhost:8080"), Some(&cookie)).map(drop);
        let held: Vec<_> = (0..MAX_CONNECTIONS)
            .map(|_| g.admit(Some("localhost:8080"), Some("http://localhost:8080"), Some(&cookie)).unwrap())
            .collect();
        assert_eq!(own(&g).unwrap_err().status, 503);
        drop(held);
        assert!(own(&g).is_ok());
        assert_ne!(random_token(), random_token());
        assert!(g.cookie().contains("SameSite=Strict") && g.cookie().contains(&g.token));
    }
}
