//! oxotica-viewer: the browser viewer's Rust side. [`page`] writes self-contained HTML pages
//! (three.js and the viewer's code, built from `web/src` and committed as `web/dist/viewer.js`,
//! with the run file inline) that open from disk with no network; `serve` runs the
//! shared-autonomy loop live (spraying or grasping, `live`) and streams it to the page over a
//! WebSocket.

#[cfg(feature = "serve")]
pub mod connection;
#[cfg(feature = "serve")]
pub mod guard;
#[cfg(feature = "serve")]
mod live;
pub mod page;
#[cfg(feature = "serve")]
pub mod serve;
