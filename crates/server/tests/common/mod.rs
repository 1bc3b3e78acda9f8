//! Shared test support: the test service and its tiny cell, servers over the real engine
//! ([`engine`]), a server on a loopback port and a minimal HTTP client.
#![allow(dead_code)]

pub mod engine;
pub mod frames;
pub mod http;
pub mod perceive;
pub mod scene;
pub mod service;

use std::net::SocketAddr;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use semcell_server::{App, CellService, ServerConfig};

pub use service::TestService;

/// A server running on its own thread and runtime; stops when dropped.
pub struct Running {
    /// Where it listens.
    pub addr: SocketAddr,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Drop for Running {
    fn drop(&mut self) {
        if let Some(s) = self.stop.take() {
            let _ = s.send(());
        }
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// Starts the server for `service` on 127.0.0.1 (a free port), with `config`'s roots
/// and limits.
pub fn start(service: Arc<dyn CellService>, config: ServerConfig) -> Running {
    let app = App::new(service, config).expect("server state");
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let (addr_tx, addr_rx) = std::sync::mpsc::channel();
    let thread = std::thread::spawn(move || {
        let rt = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .enable_all()
            .build()
            .unwrap();
        rt.block_on(async move {
            let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
            addr_tx.send(listener.local_addr().unwrap()).unwrap();
            semcell_server::serve(listener, app, async {
                let _ = rx.await;
            })
            .await
            .unwrap();
        });
    });
    let addr = addr_rx
        .recv_timeout(Duration::from_secs(10))
        .expect("server address");
    Running {
        addr,
        stop: Some(tx),
        thread: Some(thread),
    }
}

/// A cell directory and a data root in a temp dir, with a mini dataset
/// (`data/mini`: frame 0 the full cell, frame 1 without the screwdriver).
pub fn cell_and_data(tmp: &Path) -> ServerConfig {
    let cell = tmp.join("cell");
    let data = tmp.join("data");
    std::fs::create_dir_all(&cell).unwrap();
    scene::write_dataset(
        &data.join("mini"),
        &[
            scene::render("full", &[]),
            scene::render("taken", &["screwdriver"]),
        ],
    );
    ServerConfig {
        cell_dir: cell,
        data_roots: vec![data],
        body_limit_bytes: 2 * 1024 * 1024,
        ..ServerConfig::default()
    }
}

/// A server over a [`TestService`] in `tmp`, jobs taking 5 steps of `step_ms`.
pub fn test_server(tmp: &Path, step_ms: u64) -> Running {
    let config = cell_and_data(tmp);
    let service = TestService::new(&config.cell_dir, Duration::from_millis(step_ms));
    start(Arc::new(service), config)
}

/// Every file under `dir` with its bytes, sorted.
pub fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push((p.display().to_string(), std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}
