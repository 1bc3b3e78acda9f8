//! `builtin_interfaces`: time stamps and durations.

use crate::message::ros_message;

ros_message! {
    /// A point in time: seconds and nanoseconds since the Unix epoch (or the clock's zero).
    pub struct Time = "builtin_interfaces/msg/Time" {
        /// Whole seconds.
        pub sec: i32,
        /// Nanoseconds past `sec`, below 10^9.
        pub nanosec: u32,
    }

    /// A span of time: seconds and nanoseconds.
    pub struct Duration = "builtin_interfaces/msg/Duration" {
        /// Whole seconds.
        pub sec: i32,
        /// Nanoseconds past `sec`, below 10^9.
        pub nanosec: u32,
    }
}

impl Time {
    /// The stamp `ns` nanoseconds after zero (saturating at the `i32` seconds range).
    pub fn from_nanos(ns: i64) -> Self {
        let sec = ns
            .div_euclid(1_000_000_000)
            .clamp(i32::MIN as i64, i32::MAX as i64) as i32;
        Self {
            sec,
            nanosec: ns.rem_euclid(1_000_000_000) as u32,
        }
    }

    /// The stamp `t_s` seconds after zero, to the nearest nanosecond of its fraction
    /// (whole seconds and fraction split first, so no precision is lost to a 10^18 ns
    /// product).
    pub fn from_secs_f64(t_s: f64) -> Self {
        let sec = t_s.floor();
        let ns = ((t_s - sec) * 1e9).round() as i64;
        Self::from_nanos(sec as i64 * 1_000_000_000 + ns)
    }

    /// Nanoseconds since zero.
    pub fn as_nanos(&self) -> i64 {
        self.sec as i64 * 1_000_000_000 + self.nanosec as i64
    }

    /// Seconds since zero.
    pub fn as_secs_f64(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}
