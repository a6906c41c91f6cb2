//! petal's interactive page: `petal serve` (or `petal-serve`) starts a
//! server on 127.0.0.1 and serves one page that draws a mesh and changes it
//! under the mouse: vertex and edge insertions and deletions in Savchenko's
//! any-triangulation form or the Delaunay form, and refinement step by step
//! with circumcentres, off-centres or aCute's locally optimal points, two
//! methods side by side.
//!
//! The page is HTML, JavaScript and CSS embedded in the binary (no build
//! step). The server keeps one mesh per page session and answers each
//! request with the triangles removed and added, not the whole mesh
//! ([`view`]). The HTTP stack (axum on tokio) lives in this crate only, so
//! the library crates never pull it.
//!
//! Safe by default: the server binds 127.0.0.1 unless told otherwise,
//! answers only requests whose `Host` is its own address (no DNS
//! rebinding) and whose `Origin`, if any, is its own page, refuses bodies
//! over a limit before reading them, answers every malformed request with
//! a 4xx and a message, and drops sessions idle for longer than a timeout.
//!
//! ```no_run
//! let config = petal_serve::Config::default();
//! let running = petal_serve::spawn(config)?;
//! println!("open http://{}/", running.address());
//! running.wait();
//! # Ok::<(), std::io::Error>(())
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod cli;
pub mod files;
pub mod protocol;
mod server;
pub mod session;
pub mod view;

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::sync::Arc;
use std::time::Duration;

/// How the server runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Where to listen: 127.0.0.1 on port 8040 unless `--listen` says
    /// otherwise (port 0 takes a free one).
    pub listen: SocketAddr,
    /// Further names the `Host` header may carry (with `--listen` on an
    /// outward address: the name people type).
    pub allowed_hosts: Vec<String>,
    /// The file each new page session opens, as name and text; the
    /// flower sample when `None`.
    pub initial: Option<(String, String)>,
    /// A session idle this long is dropped with its mesh.
    pub session_timeout: Duration,
    /// Sessions open at most.
    pub max_sessions: usize,
    /// The most vertices a file opened on the page may have (its whole
    /// mesh goes to the page once, and its undo entries stay in memory).
    pub max_vertices: usize,
    /// The largest file a page may upload, in bytes.
    pub max_upload: usize,
    /// The largest other request body, in bytes.
    pub max_request: usize,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            listen: SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), 8040),
            allowed_hosts: Vec::new(),
            initial: None,
            session_timeout: Duration::from_secs(30 * 60),
            max_sessions: 16,
            max_vertices: 1_000_000,
            max_upload: 64 << 20,
            max_request: 64 << 10,
        }
    }
}

/// A server running on its own threads.
pub struct Running {
    address: SocketAddr,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<std::io::Result<()>>>,
}

impl Running {
    /// The address it listens on.
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// Blocks until the server ends (it does not, unless it fails).
    pub fn wait(mut self) -> std::io::Result<()> {
        match self.thread.take() {
            Some(t) => t.join().unwrap_or(Ok(())),
            None => Ok(()),
        }
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The `Host` values that name this server: its address with the port,
/// and for a loopback address `localhost` too.
fn host_names(config: &Config, address: SocketAddr) -> Vec<String> {
    let port = address.port();
    let mut hosts = vec![match address.ip() {
        IpAddr::V4(ip) => format!("{ip}:{port}"),
        IpAddr::V6(ip) => format!("[{ip}]:{port}"),
    }];
    if address.ip().is_loopback() {
        hosts.extend([
            format!("localhost:{port}"),
            format!("127.0.0.1:{port}"),
            format!("[::1]:{port}"),
        ]);
    }
    for name in &config.allowed_hosts {
        let has_port = !name.ends_with(']')
            && name
                .rsplit_once(':')
                .is_some_and(|(_, p)| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()));
        hosts.push(if has_port {
            name.clone()
        } else {
            format!("{name}:{port}")
        });
    }
    hosts.sort();
    hosts.dedup();
    hosts
}

/// Binds the address and serves on threads of its own until the returned
/// handle is dropped.
///
/// # Errors
/// The address cannot be bound (in use, not this machine's).
pub fn spawn(config: Config) -> std::io::Result<Running> {
    // Everything async lives on the server's own thread, so that a caller
    // inside another runtime (a test, an application) can start one too.
    let (ready, bound) = std::sync::mpsc::channel::<std::io::Result<SocketAddr>>();
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let thread = std::thread::Builder::new()
        .name("petal-serve".into())
        .spawn(move || -> std::io::Result<()> {
            let runtime = match tokio::runtime::Builder::new_multi_thread()
                .worker_threads(2)
                .enable_all()
                .build()
            {
                Ok(r) => r,
                Err(e) => {
                    let _ = ready.send(Err(std::io::Error::new(e.kind(), e.to_string())));
                    return Err(e);
                }
            };
            runtime.block_on(async move {
                let listener = match tokio::net::TcpListener::bind(config.listen).await {
                    Ok(l) => l,
                    Err(e) => {
                        let _ = ready.send(Err(std::io::Error::new(e.kind(), e.to_string())));
                        return Err(e);
                    }
                };
                let address = listener.local_addr()?;
                let hosts = host_names(&config, address);
                let shared = Arc::new(server::Shared::new(config, hosts));
                let _ = ready.send(Ok(address));
                let sweeper = shared.clone();
                let every = (sweeper.config.session_timeout / 4)
                    .clamp(Duration::from_millis(50), Duration::from_secs(30));
                tokio::spawn(async move {
                    let mut tick = tokio::time::interval(every);
                    loop {
                        tick.tick().await;
                        sweeper.sweep();
                    }
                });
                // Small replies at once, not after the peer's delayed ACK.
                let listener = axum::serve::ListenerExt::tap_io(listener, |tcp| {
                    let _ = tcp.set_nodelay(true);
                });
                axum::serve(listener, server::router(shared))
                    .with_graceful_shutdown(async {
                        let _ = stopped.await;
                    })
                    .await
            })
        })?;
    let address = bound
        .recv()
        .map_err(|_| std::io::Error::other("the server thread ended before it listened"))??;
    Ok(Running {
        address,
        stop: Some(stop),
        thread: Some(thread),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loopback_answers_to_its_names_and_the_allowed_ones() {
        let config = Config {
            allowed_hosts: vec!["mesh.example".into()],
            ..Config::default()
        };
        let hosts = host_names(&config, "127.0.0.1:9000".parse().unwrap());
        for h in [
            "127.0.0.1:9000",
            "localhost:9000",
            "[::1]:9000",
            "mesh.example:9000",
        ] {
            assert!(hosts.contains(&h.to_string()), "{h} in {hosts:?}");
        }
        assert!(!hosts.contains(&"127.0.0.1:9001".to_string()));
        let outward = host_names(&Config::default(), "10.1.2.3:80".parse().unwrap());
        assert_eq!(outward, vec!["10.1.2.3:80".to_string()]);
    }
}
