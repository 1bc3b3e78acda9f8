//! `std_msgs`: the message header, strings and colours.

use crate::message::ros_message;
use crate::types::builtin_interfaces::Time;

ros_message! {
    /// Stamp and coordinate frame of the data in a message.
    pub struct Header = "std_msgs/msg/Header" {
        /// Acquisition time.
        pub stamp: Time,
        /// Frame the data is expressed in (`camera_color_optical_frame`, `map`).
        pub frame_id: String,
    }

    /// A string.
    pub struct StringMsg = "std_msgs/msg/String" {
        /// The text.
        pub data: String,
    }

    /// An RGBA colour, each channel in [0, 1].
    pub struct ColorRGBA = "std_msgs/msg/ColorRGBA" {
        /// Red.
        pub r: f32,
        /// Green.
        pub g: f32,
        /// Blue.
        pub b: f32,
        /// Alpha (1 = opaque).
        pub a: f32,
    }
}
