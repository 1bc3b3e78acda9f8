//! The examples of rmw_zenoh's `docs/design.md`, reproduced key for key.

use super::*;

const STRING_HASH: &str = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18";

#[test]
fn chatter_keys_are_the_design_documents() {
    let dds = dds_type_name("std_msgs/msg/String").unwrap();
    assert_eq!(dds, "std_msgs::msg::dds_::String_");
    assert_eq!(
        data_key(0, &qualify("/", "chatter"), &dds, STRING_HASH),
        format!("0/chatter/std_msgs::msg::dds_::String_/{STRING_HASH}")
    );
    assert_eq!(
        data_key(0, &qualify("/robot1", "chatter"), &dds, STRING_HASH),
        format!("0/robot1/chatter/std_msgs::msg::dds_::String_/{STRING_HASH}")
    );
    let listener = NodeName {
        domain_id: 2,
        namespace: "/".into(),
        name: "listener".into(),
        enclave: "/".into(),
    };
    let zid = "aac3178e146ba6f1fc6e6a4085e77f21";
    assert_eq!(
        liveliness_key(&listener, zid, 0, 0, EntityKind::Node, None),
        format!("@ros2_lv/2/{zid}/0/0/NN/%/%/listener")
    );
    let sub = TopicPart {
        name: "/chatter",
        dds_type: &dds,
        type_hash: STRING_HASH,
        qos: Qos::reliable(10),
    };
    assert_eq!(
        liveliness_key(&listener, zid, 0, 10, EntityKind::Subscription, Some(&sub)),
        format!(
            "@ros2_lv/2/{zid}/0/10/MS/%/%/listener/%chatter/std_msgs::msg::dds_::String_/{STRING_HASH}/::,10:,:,:,,"
        )
    );
}

#[test]
fn qos_strings_leave_defaults_empty() {
    assert_eq!(Qos::reliable(Qos::DEFAULT_DEPTH).to_keyexpr(), "::,:,:,:,,");
    assert_eq!(Qos::reliable(7).to_keyexpr(), "::,7:,:,:,,");
    assert_eq!(Qos::latched(1).to_keyexpr(), ":1:,1:,:,:,,");
    let best_effort = Qos {
        reliable: false,
        ..Qos::reliable(5)
    };
    assert_eq!(best_effort.to_keyexpr(), "2::,5:,:,:,,");
}

#[test]
fn service_types_and_names() {
    assert_eq!(
        dds_type_name("semcell_msgs/srv/FindTool").as_deref(),
        Some("semcell_msgs::srv::dds_::FindTool_")
    );
    for bad in [
        "String",
        "std_msgs/String",
        "a/action/B",
        "/msg/X",
        "a/msg/",
        "a/msg/B/c",
    ] {
        assert_eq!(dds_type_name(bad), None, "{bad}");
    }
    assert_eq!(qualify("/", "/semcell/cloud"), "/semcell/cloud");
    assert_eq!(qualify("/cell", "find_tool/"), "/cell/find_tool");
    assert_eq!(mangle("/a/b"), "%a%b");
}
