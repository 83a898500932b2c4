//! What one client can hold of `oxotica serve`, bounded: connections, time and messages.
//!
//! [`Guard`](crate::guard::Guard) decides *who* may drive the session; this module bounds what
//! any client, admitted or not, can take from it:
//! - **TCP connections**: at most [`ServeLimits::connections`] open at once. The listener takes
//!   no connection past that (later ones wait in the kernel's backlog), so clients cannot run
//!   the process out of file descriptors, and the recording can always be written.
//! - **The handshake**: a connection must have had its first answer within
//!   [`ServeLimits::handshake`] of being accepted (a client that opens a socket and sends
//!   nothing, or trickles its request a byte at a time, is closed).
//! - **Idleness**: after that, a connection that sends nothing for [`ServeLimits::idle`] is
//!   closed. The live socket pings its page a few times per idle period, and a browser answers
//!   pings by itself, so an open page is never idle.
//! - **Messages**: a socket may send [`ServeLimits::messages_per_second`] on average, in bursts
//!   of up to as many again ([`MessageBudget`]); past that it is told why and closed.

use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};
use tokio::time::Sleep;

/// The bounds of [module](self); [`Default`] is what `oxotica serve` uses.
#[derive(Debug, Clone)]
pub struct ServeLimits {
    /// The most TCP connections open at once (pages, sockets, anything else).
    pub connections: usize,
    /// How long a connection has from being accepted to its first answer.
    pub handshake: Duration,
    /// How long an answered connection may send nothing.
    pub idle: Duration,
    /// A socket's sustained message rate (the page sends at most one per frame, 60 a second).
    pub messages_per_second: f64,
}

impl Default for ServeLimits {
    fn default() -> Self {
        ServeLimits {
            connections: 32,
            handshake: Duration::from_secs(10),
            idle: Duration::from_secs(60),
            messages_per_second: 200.0,
        }
    }
}

/// A TCP listener that holds at most [`ServeLimits::connections`] connections, each a
/// [`BoundedStream`].
pub struct BoundedListener {
    inner: TcpListener,
    permits: Arc<Semaphore>,
    limits: ServeLimits,
}

impl BoundedListener {
    pub fn new(inner: TcpListener, limits: ServeLimits) -> Self {
        BoundedListener { inner, permits: Arc::new(Semaphore::new(limits.connections.max(1))), limits }
    }
}

impl axum::serve::Listener for BoundedListener {
    type Io = BoundedStream;
    type Addr = std::net::SocketAddr;

    async fn accept(&mut self) -> (Self::Io, Self::Addr) {
        // Wait for a free slot before accepting: a connection past the limit stays in the
        // backlog and holds no descriptor of ours.
        let permit = self.permits.clone().acquire_owned().await.expect("the semaphore is never closed");
        loop {
            match self.inner.accept().await {
                Ok((stream, address)) => return (BoundedStream::new(stream, permit, &self.limits), address),
                // Out of descriptors or a connection reset before it was accepted: retry after a
                // pause (what axum's own listener does).
                Err(_) => tokio::time::sleep(Duration::from_millis(50)).await,
            }
        }
    }

    fn local_addr(&self) -> io::Result<Self::Addr> {
        self.inner.local_addr()
    }
}

/// A connection that fails its reads once its deadline passes: [`ServeLimits::handshake`]
/// after it was accepted until its first answer, then [`ServeLimits::idle`] after the last
/// byte it sent. Its slot of the listener is given back when it is dropped.
pub struct BoundedStream {
    stream: TcpStream,
    _slot: OwnedSemaphorePermit,
    deadline: Pin<Box<Sleep>>,
    idle: Duration,
    answered: bool,
}

impl BoundedStream {
    fn new(stream: TcpStream, slot: OwnedSemaphorePermit, limits: &ServeLimits) -> Self {
        BoundedStream {
            stream,
            _slot: slot,
            deadline: Box::pin(tokio::time::sleep(limits.handshake)),
            idle: limits.idle,
            answered: false,
        }
    }

    fn extend(&mut self) {
        let next = tokio::time::Instant::now() + self.idle;
        self.deadline.as_mut().reset(next);
    }
}

impl AsyncRead for BoundedStream {
    fn poll_read(self: Pin<&mut Self>, cx: &mut Context<'_>, buf: &mut ReadBuf<'_>) -> Poll<io::Result<()>> {
        let this = self.get_mut();
        let before = buf.filled().len();
        match Pin::new(&mut this.stream).poll_read(cx, buf) {
            Poll::Ready(Ok(())) => {
                if this.answered && buf.filled().len() > before {
                    this.extend();
                }
                Poll::Ready(Ok(()))
            }
            Poll::Ready(Err(e)) => Poll::Ready(Err(e)),
            // Nothing to read: the deadline's wake-up is registered with the read's.
            Poll::Pending => match this.deadline.as_mut().poll(cx) {
                Poll::Ready(()) => Poll::Ready(Err(io::Error::new(
                    io::ErrorKind::TimedOut,
                    if this.answered { "idle for too long" } else { "no request in time" },
                ))),
                Poll::Pending => Poll::Pending,
            },
        }
    }
}

impl AsyncWrite for BoundedStream {
    fn poll_write(self: Pin<&mut Self>, cx: &mut Context<'_>, data: &[u8]) -> Poll<io::Result<usize>> {
        let this = self.get_mut();
        if !this.answered {
            this.answered = true;
            this.extend();
        }
        Pin::new(&mut this.stream).poll_write(cx, data)
    }

    fn poll_flush(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.get_mut().stream).poll_flush(cx)
    }

    fn poll_shutdown(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.get_mut().stream).poll_shutdown(cx)
    }

    fn poll_write_vectored(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let this = self.get_mut();
        if !this.answered {
            this.answered = true;
            this.extend();
        }
        Pin::new(&mut this.stream).poll_write_vectored(cx, bufs)
    }

    fn is_write_vectored(&self) -> bool {
        self.stream.is_write_vectored()
    }
}

/// A socket's message allowance: a token bucket of `rate` tokens a second holding at most
/// `rate` (one second's worth of burst on top of the sustained rate).
pub struct MessageBudget {
    rate: f64,
    tokens: f64,
    last: Instant,
}

impl MessageBudget {
    pub fn new(rate: f64) -> Self {
        MessageBudget { rate, tokens: rate, last: Instant::now() }
    }

    /// Whether one more message fits the allowance now (and takes it if so).
    pub fn take(&mut self, now: Instant) -> bool {
        let elapsed = now.saturating_duration_since(self.last).as_secs_f64();
        self.last = now;
        self.tokens = (self.tokens + elapsed * self.rate).min(self.rate);
        if self.tokens >= 1.0 {
            self.tokens -= 1.0;
            true
        } else {
            false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_allows_its_rate_and_a_second_of_burst_and_no_more() {
        let start = Instant::now();
        let mut budget = MessageBudget { rate: 4.0, tokens: 4.0, last: start };
        // The burst: four at once, then none.
        assert_eq!((0..20).filter(|_| budget.take(start)).count(), 4);
        // The rate: over the next 10 s at 8 tries a second (half a token each), 40 pass.
        let passed = (1..=80).filter(|k| budget.take(start + Duration::from_millis(125 * k))).count();
        assert_eq!(passed, 40);
        // Unused time refills to one burst, not more.
        let later = start + Duration::from_secs(100);
        assert_eq!((0..50).filter(|_| budget.take(later)).count(), 4);
    }
}
