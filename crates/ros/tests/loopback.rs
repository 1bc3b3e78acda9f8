//! The transport between two of our own nodes on 127.0.0.1 (no Python needed): a
//! sample's attachment and GID, a latched topic fetched by a late advanced subscriber,
//! and a service call whose reply echoes the request's sequence number and GID. The
//! interop test against a peer nobody here wrote is `crates/cli/tests/ros_cli.rs`.

use std::sync::mpsc;
use std::sync::Arc;
use std::time::Duration;

use semcell_msgs::types::semcell::{FindTool, FindToolRequest, FindToolResponse};
use semcell_msgs::types::std_msgs::StringMsg;
use semcell_msgs::{Message, Service};
use semcell_ros::attachment::{gid_of, now_ns, Attachment};
use semcell_ros::config::ZenohOptions;
use semcell_ros::names::{NodeName, Qos};
use semcell_ros::node::Node;
use zenoh::Wait;
use zenoh_ext::{AdvancedSubscriberBuilderExt, HistoryConfig};

fn name(n: &str) -> NodeName {
    NodeName {
        domain_id: 7,
        namespace: "/cell".into(),
        name: n.into(),
        enclave: "/".into(),
    }
}

/// A listening peer on a free loopback port and a client connected to it.
fn pair() -> (Arc<Node>, Arc<Node>) {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let peer = ZenohOptions {
        overrides: Some(format!(
            "mode=\"peer\";listen/endpoints=[\"tcp/127.0.0.1:{port}\"];connect/endpoints=[]"
        )),
        ..Default::default()
    };
    let a = Node::open(peer.build().unwrap(), name("a")).unwrap();
    let client = ZenohOptions {
        connect: vec![format!("tcp/127.0.0.1:{port}")],
        ..Default::default()
    };
    let b = Node::open(client.build().unwrap(), name("b")).unwrap();
    (a, b)
}

#[test]
fn samples_latched_topics_and_services_cross_two_nodes() {
    let (a, b) = pair();
    let (tx, rx) = mpsc::channel();
    let _sub = a
        .subscribe::<StringMsg, _>("chatter", Qos::reliable(10), move |m, att| {
            let _ = tx.send((m, att));
        })
        .unwrap();
    let publisher = b
        .publisher::<StringMsg>("chatter", Qos::reliable(10))
        .unwrap();
    assert_eq!(
        publisher.key(),
        format!(
            "7/cell/chatter/std_msgs::msg::dds_::String_/{}",
            StringMsg::TYPE_HASH
        )
    );
    let token = b
        .token_keys()
        .into_iter()
        .find(|k| k.contains("/MP/"))
        .unwrap();
    assert_eq!(publisher.gid(), gid_of(&token));
    std::thread::sleep(Duration::from_millis(500));
    let msg = StringMsg {
        data: "hello".into(),
    };
    assert_eq!(publisher.publish(&msg).unwrap(), 1);
    let (got, att) = rx.recv_timeout(Duration::from_secs(10)).expect("a sample");
    assert_eq!(got.unwrap(), msg);
    let att = att.expect("an rmw_zenoh attachment");
    assert_eq!((att.sequence_number, att.gid), (1, gid_of(&token)));
    assert!((att.source_timestamp_ns - now_ns()).abs() < 10_000_000_000);

    // Latched: published before anyone listens, fetched by a late advanced subscriber.
    let latched = b
        .publisher::<StringMsg>("latched", Qos::latched(1))
        .unwrap();
    latched.publish(&StringMsg { data: "old".into() }).unwrap();
    latched
        .publish(&StringMsg {
            data: "last".into(),
        })
        .unwrap();
    std::thread::sleep(Duration::from_millis(500));
    let late = a
        .session()
        .expect("a Zenoh node")
        .declare_subscriber(latched.key().to_string())
        .history(
            HistoryConfig::default()
                .detect_late_publishers()
                .max_samples(1),
        )
        .wait()
        .unwrap();
    let sample = late
        .recv_timeout(Duration::from_secs(10))
        .unwrap()
        .expect("the cached sample");
    let cached = StringMsg::from_cdr(&sample.payload().to_bytes()).unwrap();
    assert_eq!(
        cached.data, "last",
        "a cache of depth 1 keeps the last sample"
    );

    // A service: the reply carries the request's sequence number and client GID.
    let server = a.service::<FindTool>("find_tool").unwrap();
    let key = server.key().to_string();
    let serve = std::thread::spawn(move || {
        let r = server.next(Duration::from_secs(10)).expect("a request");
        let q = r.request.clone().unwrap();
        let response = FindToolResponse {
            success: true,
            message: format!("asked for {}", q.tool_name),
            ..Default::default()
        };
        r.reply(&response).unwrap();
    });
    std::thread::sleep(Duration::from_millis(500));
    let request = Attachment {
        sequence_number: 42,
        source_timestamp_ns: now_ns(),
        gid: [9; 16],
    };
    let req = FindToolRequest {
        tool_name: "hammer".into(),
        ..Default::default()
    };
    let replies = b
        .session()
        .expect("a Zenoh node")
        .get(key)
        .payload(req.to_cdr())
        .attachment(request.encode())
        .target(zenoh::query::QueryTarget::AllComplete)
        .timeout(Duration::from_secs(10))
        .wait()
        .unwrap();
    let reply = replies
        .recv_timeout(Duration::from_secs(10))
        .unwrap()
        .expect("a reply");
    let sample = reply.result().expect("an ok reply");
    let response = <FindTool as Service>::Response::from_cdr(&sample.payload().to_bytes()).unwrap();
    assert_eq!(response.message, "asked for hammer");
    let att = Attachment::decode(&sample.attachment().unwrap().to_bytes()).unwrap();
    assert_eq!((att.sequence_number, att.gid), (42, [9; 16]));
    serve.join().unwrap();
    let tokens = a.token_keys();
    assert!(
        tokens[0].starts_with("@ros2_lv/7/") && tokens[0].ends_with("/0/0/NN/%/%cell/a"),
        "{tokens:?}"
    );
    assert!(
        tokens.iter().any(|t| t
            .contains("/SS/%/%cell/a/%cell%find_tool/semcell_msgs::srv::dds_::FindTool_/RIHS01_")),
        "{tokens:?}"
    );
}
