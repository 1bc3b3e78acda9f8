//! The network check of the DDS interop test: every destination a traced process sent to
//! or connected to, read from `strace -f -e trace=network` output, must be in
//! 127.0.0.0/8 (or `::1`, or IPv4-mapped 127/8) and must not be multicast.
//!
//! strace prints IPv4 socket addresses as `sin_addr=inet_addr("A.B.C.D")` and IPv6 ones as
//! `inet_pton(AF_INET6, "ADDR", &sin6_addr)` (strace(1), "-e trace=network", and its
//! `print_sockaddr`), inside `sendto`, `sendmsg` (`msg_name=`), `sendmmsg` and `connect`
//! calls. `AF_UNIX` and `AF_NETLINK` destinations never leave the machine and are not
//! addresses here.

use std::net::{IpAddr, Ipv4Addr};

/// The syscalls that name a destination.
const SENDS: [&str; 4] = ["sendto(", "sendmsg(", "sendmmsg(", "connect("];

/// An address a trace line sent to or connected to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Destination {
    /// The address.
    pub addr: IpAddr,
    /// The whole trace line.
    pub line: String,
}

fn quoted_after<'a>(line: &'a str, marker: &str) -> Vec<&'a str> {
    let mut out = Vec::new();
    let mut rest = line;
    while let Some(i) = rest.find(marker) {
        rest = &rest[i + marker.len()..];
        if let Some(end) = rest.find('"') {
            out.push(&rest[..end]);
            rest = &rest[end..];
        }
    }
    out
}

/// Every IP destination of the send/connect calls in `trace`.
pub fn destinations(trace: &str) -> Vec<Destination> {
    let mut out = Vec::new();
    for line in trace.lines() {
        // `[pid N] sendto(...` or `N sendto(...` (with -f -o) or `sendto(...`.
        let Some(call) = SENDS.iter().find_map(|s| line.find(s).map(|i| &line[i..])) else {
            continue;
        };
        let addrs = quoted_after(call, "inet_addr(\"")
            .into_iter()
            .chain(quoted_after(call, "inet_pton(AF_INET6, \""));
        for a in addrs {
            if let Ok(addr) = a.parse::<IpAddr>() {
                out.push(Destination {
                    addr,
                    line: line.to_string(),
                });
            }
        }
    }
    out
}

/// True for an address that stays on this machine and is not multicast.
pub fn confined(addr: &IpAddr) -> bool {
    let v4 = match addr {
        IpAddr::V4(a) => Some(*a),
        IpAddr::V6(a) if a.is_loopback() => return true,
        IpAddr::V6(a) => a.to_ipv4_mapped(),
    };
    v4.is_some_and(|a: Ipv4Addr| a.is_loopback() && !a.is_multicast())
}

/// The destinations of `trace` outside 127.0.0.0/8 or multicast.
pub fn violations(trace: &str) -> Vec<Destination> {
    destinations(trace)
        .into_iter()
        .filter(|d| !confined(&d.addr))
        .collect()
}
