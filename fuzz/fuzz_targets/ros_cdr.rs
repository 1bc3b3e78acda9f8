//! ROS 2 CDR: the first byte picks a message type (every `semcell_msgs` type, sorted by
//! ROS name), the rest is decoded as it. Any input: an error or a message, never a
//! panic or a huge allocation; a decoded message encodes to bytes that decode and encode
//! to the same bytes again.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_msgs::Message;

fn round_trip<T: Message>(payload: &[u8]) {
    let Ok(msg) = T::from_cdr(payload) else {
        return;
    };
    let once = msg.to_cdr();
    let again = T::from_cdr(&once)
        .expect("our own encoding decodes")
        .to_cdr();
    assert_eq!(once, again, "{} does not round-trip", T::TYPE_NAME);
}

macro_rules! decoders {
    ($($t:ty),*) => {{
        let mut all: Vec<(&'static str, fn(&[u8]))> = vec![$((<$t as Message>::TYPE_NAME, round_trip::<$t>)),*];
        all.sort_by_key(|(name, _)| *name);
        all
    }};
}

fuzz_target!(|data: &[u8]| {
    let Some((&pick, payload)) = data.split_first() else {
        return;
    };
    let all = semcell_msgs::with_all_messages!(decoders);
    (all[pick as usize % all.len()].1)(payload);
});
