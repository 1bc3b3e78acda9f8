//! Bounded load test on loopback: 8 concurrent clients, 1000 requests in all (a mix of
//! state polls, ontology reads and writes, result JSON and PNGs, the page), no errors,
//! and resident memory after within 10 % of before (after a warm-up of 200 requests, so
//! allocator pools and lazily built state are in place). Prints the figures.

mod common;

use std::time::Instant;

use common::http;

const CLIENTS: usize = 8;
const REQUESTS: usize = 1000;
const WARM_UP: usize = 200;

fn rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// Request `i` of the mix; returns the status.
fn one(addr: std::net::SocketAddr, i: usize) -> (u16, &'static str) {
    let tools = ["screwdriver", "cup", "hammer"];
    let (path, r) = match i % 8 {
        0..=2 => ("/api/state", http::get(addr, "/api/state")),
        3 => ("/api/ontology", http::get(addr, "/api/ontology")),
        4 => {
            let rel = serde_json::json!({"dynamic": tools[i % 3], "static": "table", "task": format!("task {}", i % 5)});
            (
                "PUT /api/ontology",
                http::json(addr, "PUT", "/api/ontology", &rel),
            )
        }
        5 => (
            "/api/results/survey",
            http::get(addr, "/api/results/survey"),
        ),
        6 => (
            "/api/results/survey/masks.png",
            http::get(addr, "/api/results/survey/masks.png"),
        ),
        _ => ("/", http::get(addr, "/")),
    };
    (r.status, path)
}

fn burst(addr: std::net::SocketAddr, total: usize) -> Vec<String> {
    let per = total / CLIENTS;
    let handles: Vec<_> = (0..CLIENTS)
        .map(|c| {
            std::thread::spawn(move || {
                let mut errors = Vec::new();
                for k in 0..per {
                    let (status, path) = one(addr, c * per + k);
                    if status != 200 {
                        errors.push(format!("{path}: {status}"));
                    }
                }
                errors
            })
        })
        .collect();
    handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect()
}

#[test]
fn thousand_requests_from_eight_clients_without_errors_or_memory_growth() {
    let tmp = tempfile::tempdir().unwrap();
    let server = common::test_server(tmp.path(), 1);
    let addr = server.addr;
    assert_eq!(
        http::request(addr, "POST", "/api/survey?wait=true", "", b"").status,
        200
    );
    assert!(burst(addr, WARM_UP).is_empty(), "errors during warm-up");
    let before = rss_kib();
    let t0 = Instant::now();
    let errors = burst(addr, REQUESTS);
    let secs = t0.elapsed().as_secs_f64();
    let after = rss_kib();
    let growth = (after as f64 - before as f64) / before.max(1) as f64;
    eprintln!(
        "load: {REQUESTS} requests from {CLIENTS} clients in {secs:.2} s ({:.0} req/s); RSS {before} KiB -> {after} KiB ({:+.1} %)",
        REQUESTS as f64 / secs,
        growth * 100.0
    );
    assert!(
        errors.is_empty(),
        "{} errors, first: {:?}",
        errors.len(),
        &errors[..errors.len().min(5)]
    );
    assert!(before > 0, "VmRSS not readable");
    assert!(
        growth < 0.10,
        "RSS grew {:.1} % (limit 10 %)",
        growth * 100.0
    );
}
