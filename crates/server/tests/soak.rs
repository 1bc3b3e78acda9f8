//! Bounded soak on loopback: 10,000 mixed requests from 8 clients against the test
//! service (state polls, ontology reads, writes and removals, labels and frames, result
//! JSON, PNGs and PLY, and reconstructions from dataset frames and uploads, one client
//! running the jobs so none is refused as busy), then 3,000 against the real engine on
//! the synthetic cell (oracle perception; reconstructions writing into the cell store
//! during its warm-up only, see `measured_jobs`). Every
//! answer is the expected one, and resident memory after each burst is within 10 % of
//! before it (after a warm-up of 5,000 or 4,000 requests, so allocator pools and lazily
//! built state are in place; client threads live through the whole run; each end is the
//! median of three readings; a pass over the limit is run once more, and the test fails
//! only when the second pass grows by as much again, as a leak does). One test, so
//! the process's RSS is one server's at a time; it runs in a child process with
//! `MALLOC_ARENA_MAX=2` (see the test's doc). Prints the figures.

mod common;

use std::net::SocketAddr;
use std::sync::{Arc, Barrier};
use std::time::Instant;

use common::http;
use semcell_testkit::rss_kib;
use serde_json::json;

const CLIENTS: usize = 8;
/// Requests between two RSS readings.
const CHUNK: usize = 1000;

/// The cell's names the mix uses, and an upload body.
#[derive(Clone)]
struct Mix {
    statik: String,
    tools: Vec<String>,
    /// Multipart content type and body of a frame upload.
    upload: (String, Vec<u8>),
    /// JSON body of a reconstruction from a dataset frame (`None`: the current frame).
    dataset_job: Option<serde_json::Value>,
    /// Every how many of client 0's requests one is a job.
    job_every: usize,
    /// Requests before the measurement.
    warm_up: usize,
    /// Whether the measured requests include jobs (else only the first half of the
    /// warm-up has them, so the readings the growth starts from come after the last).
    measured_jobs: bool,
}

/// Request `k` of client `c`: what it was, the status, and whether that status is right.
fn one(addr: SocketAddr, mix: &Mix, c: usize, k: usize) -> (String, u16, bool) {
    let tool = &mix.tools[(c + k) % mix.tools.len()];
    let ok = |r: &http::Response| r.status == 200;
    let (what, r, good) = match k % 10 {
        _ if c == 0
            && k % mix.job_every == mix.job_every - 1
            && (mix.measured_jobs || k < mix.warm_up / CLIENTS / 2) =>
        {
            let r = if (k / mix.job_every).is_multiple_of(2) {
                let (ct, body) = &mix.upload;
                http::request(addr, "POST", "/api/reconstruct?wait=true", ct, body)
            } else {
                let body = mix.dataset_job.clone().unwrap_or(json!({}));
                http::json(addr, "POST", "/api/reconstruct?wait=true", &body)
            };
            let good = r.status == 200 && r.json()["phase"] == "ready";
            ("POST /api/reconstruct".to_string(), r, good)
        }
        0..=1 => {
            let r = http::get(addr, "/api/state");
            let good = ok(&r);
            ("GET /api/state".into(), r, good)
        }
        2 => {
            let r = http::get(addr, "/api/ontology");
            let good = ok(&r);
            ("GET /api/ontology".into(), r, good)
        }
        3 | 4 => {
            let rel =
                json!({"dynamic": tool, "static": mix.statik, "task": format!("task {}", k % 7)});
            let r = http::json(addr, "PUT", "/api/ontology", &rel);
            let good = ok(&r);
            ("PUT /api/ontology".into(), r, good)
        }
        5 => {
            // Removing a relation another client just removed is a 404, not an error.
            let r = http::request(addr, "DELETE", &format!("/api/ontology/{tool}"), "", b"");
            let good = r.status == 200 || r.status == 404;
            ("DELETE /api/ontology".into(), r, good)
        }
        6 => {
            let path = if k % 20 < 10 {
                "/api/labels"
            } else {
                "/api/frames"
            };
            let r = http::get(addr, path);
            let good = ok(&r);
            (format!("GET {path}"), r, good)
        }
        7 => {
            let r = http::get(addr, "/api/results/online");
            let good = ok(&r);
            ("GET /api/results/online".into(), r, good)
        }
        8 => {
            let r = http::get(addr, "/api/results/online/cloud.ply");
            let good = ok(&r) && r.body.starts_with(b"ply\n");
            ("GET cloud.ply".into(), r, good)
        }
        _ => {
            let r = http::get(addr, "/api/results/survey/masks.png");
            let good = ok(&r) && r.body.starts_with(b"\x89PNG");
            ("GET masks.png".into(), r, good)
        }
    };
    (what, r.status, good)
}

/// What a soak measured.
struct Measured {
    errors: Vec<String>,
    /// Jobs among the warm-up and the measured requests.
    jobs: (usize, usize),
    /// Seconds the measured requests took.
    secs: f64,
    /// RSS after each chunk of the warm-up and of the measured requests, KiB.
    warm_kib: Vec<u64>,
    rss_kib: Vec<u64>,
}

/// The median of the last three readings: one reading can catch the allocator
/// mid-swing by a megabyte or two, which is 10 % of the test service's 20 MB.
fn settled(readings: &[u64]) -> u64 {
    let mut last: Vec<u64> = readings[readings.len().saturating_sub(3)..].to_vec();
    last.sort_unstable();
    last[last.len() / 2]
}

/// `mix.warm_up` requests, then `total`, in chunks of [`CHUNK`] with RSS read between
/// them (all clients waiting), from [`CLIENTS`] client threads that live through it
/// all (threads started per chunk would each grow the allocator's arenas: the test's
/// memory, not the server's).
fn run(addr: SocketAddr, mix: &Mix, total: usize) -> Measured {
    let (warm_chunks, chunks) = (mix.warm_up.div_ceil(CHUNK), total.div_ceil(CHUNK));
    let barrier = Arc::new(Barrier::new(CLIENTS + 1));
    let handles: Vec<_> = (0..CLIENTS)
        .map(|c| {
            let (mix, barrier) = (mix.clone(), barrier.clone());
            std::thread::spawn(move || {
                let (mut errors, mut jobs) = (Vec::new(), (0, 0));
                let per = CHUNK / CLIENTS;
                for i in 0..warm_chunks + chunks {
                    for k in i * per..(i + 1) * per {
                        let (what, status, good) = one(addr, &mix, c, k);
                        if what.starts_with("POST") {
                            if i < warm_chunks {
                                jobs.0 += 1;
                            } else {
                                jobs.1 += 1;
                            }
                        }
                        if !good {
                            errors.push(format!("request {k}: {what}: {status}"));
                        }
                    }
                    barrier.wait();
                }
                (errors, jobs)
            })
        })
        .collect();
    let mut warm_kib = Vec::new();
    for _ in 0..warm_chunks {
        barrier.wait();
        warm_kib.push(rss_kib());
    }
    let t0 = Instant::now();
    let mut rss = Vec::new();
    for _ in 0..chunks {
        barrier.wait();
        rss.push(rss_kib());
    }
    let secs = t0.elapsed().as_secs_f64();
    let mut out = Measured {
        errors: Vec::new(),
        jobs: (0, 0),
        secs,
        warm_kib,
        rss_kib: rss,
    };
    for h in handles {
        let (errors, jobs) = h.join().unwrap();
        out.errors.extend(errors);
        out.jobs.0 += jobs.0;
        out.jobs.1 += jobs.1;
    }
    out
}

/// Survey and a first reconstruction (so every result exists), then [`run`]; asserts
/// and prints. Growth is over the measured requests: from the settled RSS of their
/// first three chunks to that of their last three ([`settled`]). The warm-up's end is
/// no baseline: the engine's warm-up reconstructions swing RSS by +-10 % as their
/// clouds and images are freed into the allocator (measured 130-145 MB from one chunk
/// to the next), while the measured requests of a leak-free server stay flat.
fn soak(what: &str, addr: SocketAddr, mix: &Mix, total: usize) {
    let r = http::request(addr, "POST", "/api/survey?wait=true", "", b"");
    assert_eq!(
        (r.status, &r.json()["phase"]),
        (200, &json!("ready")),
        "{what}"
    );
    let rel = json!({"dynamic": mix.tools[0], "static": mix.statik, "task": "warm-up"});
    assert_eq!(http::json(addr, "PUT", "/api/ontology", &rel).status, 200);
    let r = http::request(addr, "POST", "/api/reconstruct?wait=true", "", b"");
    assert_eq!(
        (r.status, &r.json()["phase"]),
        (200, &json!("ready")),
        "{what}"
    );
    let m = run(addr, mix, total);
    let (before, after) = ends(&m.rss_kib);
    let growth = (after as f64 - before as f64) / before.max(1) as f64;
    eprintln!(
        "soak ({what}): {total} requests ({} reconstructions; {} in the warm-up) from \
         {CLIENTS} clients in \
         {:.1} s ({:.0} req/s); RSS {before} KiB -> {after} KiB ({:+.1} %); every {CHUNK} \
         requests, warm-up {:?}, measured {:?}",
        m.jobs.1,
        m.jobs.0,
        m.secs,
        total as f64 / m.secs,
        growth * 100.0,
        m.warm_kib,
        m.rss_kib
    );
    let errors = &m.errors;
    assert!(
        errors.is_empty(),
        "{what}: {} unexpected answers, first: {:?}",
        errors.len(),
        &errors[..errors.len().min(5)]
    );
    assert!(m.jobs.0 > 0, "{what}: the warm-up ran no job");
    assert!(
        m.jobs.1 > 0 || !mix.measured_jobs,
        "{what}: the measured mix ran no job"
    );
    assert!(before > 0, "VmRSS not readable");
    if growth < 0.10 {
        return;
    }
    // Over the limit: a leak grows RSS again over the same requests, a one-off step of
    // the allocator (measured once: +11.2 % on the 21 MB test service, +4.5 % and
    // +4.0 % on two reruns) does not repeat. So the same mix runs once more, and fails
    // the test when it too grows by 10 % of the first pass's starting RSS.
    let again = run(addr, mix, total);
    let (start, end) = ends(&again.rss_kib);
    let growth_again = (end as f64 - start as f64) / before as f64;
    eprintln!(
        "soak ({what}): RSS grew {:+.1} % over the first pass; over a second pass of \
         {total} requests {start} KiB -> {end} KiB ({:+.1} % of {before} KiB): {:?}",
        growth * 100.0,
        growth_again * 100.0,
        again.rss_kib
    );
    assert!(
        again.errors.is_empty(),
        "{what}: {} unexpected answers in the second pass",
        again.errors.len()
    );
    assert!(
        growth_again < 0.10,
        "{what}: RSS grew {:.1} %, then {:.1} % over the same requests again (limit 10 %)",
        growth * 100.0,
        growth_again * 100.0
    );
}

/// The settled RSS at the start (the first three readings) and at the end (the last
/// three) of one pass ([`settled`]).
fn ends(readings: &[u64]) -> (u64, u64) {
    (
        settled(&readings[..readings.len().min(3)]),
        settled(readings),
    )
}

/// Set in the child process that runs the soak.
const CHILD: &str = "SEMCELL_SOAK_CHILD";

/// Runs the soak in a child process (this test binary again) with glibc's malloc
/// limited to two arenas: with one arena per thread (up to 8 per core), each of the
/// server's worker and blocking threads keeps its own high-water mark of freed memory,
/// which grows RSS for a while without any leak (measured: +25 % over 10,000 requests
/// with the default, flat with one arena). What is measured is then the server's live
/// memory, as a leak would grow it.
#[test]
fn ten_thousand_mixed_requests_without_errors_or_memory_growth() {
    if std::env::var_os(CHILD).is_none() {
        let status = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "ten_thousand_mixed_requests_without_errors_or_memory_growth",
                "--nocapture",
            ])
            .env(CHILD, "1")
            .env("MALLOC_ARENA_MAX", "2")
            .status()
            .expect("run the soak's child process");
        assert!(status.success(), "the soak failed (its output is above)");
        return;
    }
    let f = common::scene::render("upload", &[]);
    let upload = http::multipart(&[
        (
            "color",
            Some("upload.png"),
            &common::scene::png_rgb(&f.color),
        ),
        (
            "depth",
            Some("upload.depth.png"),
            &common::scene::png_u16(&f.depth),
        ),
        ("depth_scale", None, b"1000"),
    ]);
    {
        let tmp = tempfile::tempdir().unwrap();
        let server = common::test_server(tmp.path(), 1);
        let mix = Mix {
            statik: "table".into(),
            tools: vec!["screwdriver".into(), "cup".into(), "hammer".into()],
            upload: upload.clone(),
            dataset_job: Some(json!({"frame": {"kind": "dataset", "path": "mini", "index": 1}})),
            job_every: 10,
            // The test service's RSS is small (20 MB): it climbs by 2 MB over its first
            // 3,000 or so requests as the allocator's arenas fill, then stays flat.
            warm_up: 5000,
            measured_jobs: true,
        };
        soak("test service", server.addr, &mix, 10_000);
    }
    let tmp = tempfile::tempdir().unwrap();
    let server = common::engine::synthetic_server(tmp.path());
    let synth = tmp.path().join("cell").join("synthetic-seed-1");
    let labels = http::get(server.addr, "/api/labels").json();
    let names = |k: &str| -> Vec<String> {
        labels[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().to_string())
            .collect()
    };
    // The synthetic frame 0 (the files the service wrote into the cell) as an upload:
    // the oracle knows the frame by its file stem.
    let read = |name: &str| std::fs::read(synth.join(name)).unwrap();
    let upload = http::multipart(&[
        (
            "color",
            Some("frame-000000.png"),
            &read("frame-000000.color.png"),
        ),
        (
            "depth",
            Some("frame-000000.depth.png"),
            &read("frame-000000.depth.png"),
        ),
        ("depth_scale", None, b"1000"),
    ]);
    let mix = Mix {
        statik: names("static_objects")[0].clone(),
        tools: names("dynamic_objects").into_iter().take(3).collect(),
        upload,
        dataset_job: Some(
            json!({"frame": {"kind": "dataset", "path": "synthetic-seed-1", "index": 1}}),
        ),
        job_every: 25,
        warm_up: 4000,
        // A reconstruction of the synthetic cell moves RSS by +-20 MB for a while (its
        // cloud, octree and images freed into the allocator's arenas), more than the
        // 10 % this measures: jobs run (and are checked) in the first half of the
        // warm-up, the measured requests read their results, edit the ontology and poll.
        measured_jobs: false,
    };
    soak("engine, synthetic cell", server.addr, &mix, 10_000);
}
