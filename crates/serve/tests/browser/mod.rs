//! Debian's chromium, headless, driven over WebDriver by chromedriver: the
//! browser tests' harness. Nothing here reaches the network: the page is
//! on loopback and chromium starts with its background services off.

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use fantoccini::actions::{InputSource, MouseActions, PointerAction, MOUSE_BUTTON_LEFT};
use fantoccini::{Client, ClientBuilder};
use serde_json::{json, Value};

/// chromedriver and the client talking to it; the driver ends with it.
pub struct Browser {
    pub client: Client,
    driver: Child,
    _profile: TempDir,
}

/// A directory removed when dropped.
pub struct TempDir(pub PathBuf);

impl TempDir {
    /// Unique per call: tests run in parallel, and two chromiums on one
    /// profile directory would hand their pages to each other.
    pub fn new(name: &str) -> TempDir {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("petal-{name}-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn program(var: &str, default: &str) -> PathBuf {
    let path = std::env::var_os(var).map_or_else(|| PathBuf::from(default), PathBuf::from);
    assert!(
        path.exists(),
        "{} is missing: install Debian's chromium and chromium-driver \
         (`apt-get install chromium chromium-driver`; `cargo xtask test` does it), \
         or point {var} at it",
        path.display()
    );
    path
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

impl Browser {
    /// Starts chromedriver and a headless chromium window of this size.
    pub async fn start(width: u32, height: u32) -> Browser {
        let driver_path = program("PETAL_CHROMEDRIVER", "/usr/bin/chromedriver");
        let chromium = program("PETAL_CHROMIUM", "/usr/bin/chromium");
        let port = free_port();
        let driver = Command::new(driver_path)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let profile = TempDir::new("chromium");
        let mut caps = serde_json::Map::new();
        caps.insert(
            "goog:chromeOptions".into(),
            json!({
                "binary": chromium,
                "args": [
                    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                    "--no-first-run", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync",
                    "--disable-dev-shm-usage", "--force-device-scale-factor=1",
                    format!("--window-size={width},{height}"),
                    format!("--user-data-dir={}", profile.0.display()),
                ],
            }),
        );
        let url = format!("http://127.0.0.1:{port}");
        let started = Instant::now();
        let client = loop {
            let connector = hyper_util::client::legacy::connect::HttpConnector::new();
            match ClientBuilder::new(connector)
                .capabilities(caps.clone())
                .connect(&url)
                .await
            {
                Ok(c) => break c,
                Err(e) if started.elapsed() < Duration::from_secs(30) => {
                    let _ = e;
                    tokio::time::sleep(Duration::from_millis(100)).await;
                }
                Err(e) => panic!("chromedriver on {url} did not start chromium: {e}"),
            }
        };
        Browser {
            client,
            driver,
            _profile: profile,
        }
    }

    /// Loads the page from the server and waits until its first mesh is in.
    pub async fn open_page(&self, server: std::net::SocketAddr) {
        self.client
            .goto(&format!("http://{server}/"))
            .await
            .unwrap_or_else(|e| panic!("the page at {server} does not load: {e}"));
        self.js("return await window.petal.ready.then(() => true);")
            .await;
    }

    pub async fn js(&self, script: &str) -> Value {
        let started = Instant::now();
        let v = self
            .client
            .execute(script, vec![])
            .await
            .unwrap_or_else(|e| panic!("{script}: {e} (after {:?})", started.elapsed()));
        v
    }

    /// Waits (up to a minute) until the script returns true.
    pub async fn until(&self, what: &str, script: &str) {
        let started = Instant::now();
        loop {
            if self.js(script).await == json!(true) {
                return;
            }
            assert!(
                started.elapsed() < Duration::from_secs(60),
                "waited a minute for {what} ({script})"
            );
            tokio::time::sleep(Duration::from_millis(25)).await;
        }
    }

    /// Waits until the left pane has no request in flight.
    pub async fn settled(&self) {
        self.js("return await window.petal.panes[0].queue.then(() => true) && await window.petal.panes[1].queue.then(() => true);")
            .await;
    }

    /// The window position of a mesh point in pane `k`.
    pub async fn at(&self, k: usize, p: [f64; 2]) -> (f64, f64) {
        let v = self
            .js(&format!(
                "return window.petal.viewportOf({k}, {}, {});",
                p[0], p[1]
            ))
            .await;
        (
            v[0].as_f64().unwrap().round(),
            v[1].as_f64().unwrap().round(),
        )
    }

    /// A left click (press and release without moving) at a window point.
    pub async fn click(&self, (x, y): (f64, f64)) {
        let mouse = MouseActions::new("mouse".into())
            .then(PointerAction::MoveTo {
                duration: None,
                x,
                y,
            })
            .then(PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            })
            .then(PointerAction::Up {
                button: MOUSE_BUTTON_LEFT,
            });
        self.client.perform_actions(mouse).await.unwrap();
        self.client.release_actions().await.unwrap();
    }

    /// A drag with `button` from one window point to another, in steps.
    pub async fn drag(&self, button: u64, from: (f64, f64), to: (f64, f64), steps: usize) {
        let mut mouse = MouseActions::new("mouse".into())
            .then(PointerAction::MoveTo {
                duration: None,
                x: from.0,
                y: from.1,
            })
            .then(PointerAction::Down { button });
        for i in 1..=steps {
            let t = i as f64 / steps as f64;
            mouse = mouse.then(PointerAction::MoveTo {
                duration: Some(Duration::from_millis(10)),
                x: (from.0 + t * (to.0 - from.0)).round(),
                y: (from.1 + t * (to.1 - from.1)).round(),
            });
        }
        mouse = mouse.then(PointerAction::Up { button });
        self.client.perform_actions(mouse).await.unwrap();
        self.client.release_actions().await.unwrap();
    }

    /// Clicks the element the CSS selector names (a button, a checkbox).
    pub async fn press(&self, css: &str) {
        let element = self
            .client
            .find(fantoccini::Locator::Css(css))
            .await
            .unwrap_or_else(|e| panic!("no {css} on the page: {e}"));
        element
            .click()
            .await
            .unwrap_or_else(|e| panic!("{css} does not click: {e}"));
    }

    /// Saves a screenshot for the reviewer.
    pub async fn screenshot(&self, name: &str) -> PathBuf {
        let png = self.client.screenshot().await.unwrap();
        let dir = screenshot_dir();
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{name}.png"));
        std::fs::write(&path, png).unwrap();
        path
    }

    pub async fn close(mut self) {
        let _ = self.client.clone().close().await;
        let _ = self.driver.kill();
        let _ = self.driver.wait();
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let _ = self.driver.kill();
    }
}

/// `target/browser-screenshots/`, which the closing note's figures and a
/// reviewer open.
pub fn screenshot_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../target/browser-screenshots")
        .components()
        .collect()
}
