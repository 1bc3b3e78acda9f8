//! Service servers over a transport's [`Requests`]: each request decoded, and the
//! response sent with the request's sequence number and client GID and a new timestamp
//! (ros2/rmw_zenoh `docs/design.md`, "Service Servers"; on DDS the transport pairs the
//! reply with the request's sample identity instead).

use std::time::Duration;

use semcell_msgs::{Message, Service};

use super::transport::{Reply, Requests};
use crate::attachment::{now_ns, Attachment, GID_LEN};
use crate::RosError;

/// A service server.
pub struct ServiceServer<S> {
    requests: Box<dyn Requests>,
    key: String,
    _type: std::marker::PhantomData<fn(S)>,
}

/// One request to a service.
pub struct Request<S: Service> {
    /// The decoded request, or why it could not be decoded.
    pub request: Result<S::Request, String>,
    attachment: Option<Attachment>,
    reply: Reply,
}

impl<S: Service> ServiceServer<S> {
    pub(super) fn new(requests: Box<dyn Requests>, key: String) -> Self {
        Self {
            requests,
            key,
            _type: std::marker::PhantomData,
        }
    }

    /// The data key expression (Zenoh) or DDS request topic.
    pub fn key(&self) -> &str {
        &self.key
    }

    /// The next request, waiting at most `timeout`.
    pub fn next(&self, timeout: Duration) -> Option<Request<S>> {
        let raw = self.requests.next(timeout)?;
        let request = raw
            .payload
            .and_then(|p| S::Request::from_cdr(&p).map_err(|e| e.to_string()));
        Some(Request {
            request,
            attachment: raw.attachment,
            reply: raw.reply,
        })
    }
}

impl<S: Service> Request<S> {
    /// The client's attachment, when it sent a valid one.
    pub fn attachment(&self) -> Option<Attachment> {
        self.attachment
    }

    /// Sends the response: CDR, with the request's sequence number and client GID and
    /// a new timestamp.
    pub fn reply(self, response: &S::Response) -> Result<(), RosError> {
        let attachment = Attachment {
            sequence_number: self.attachment.map_or(0, |a| a.sequence_number),
            source_timestamp_ns: now_ns(),
            gid: self.attachment.map_or([0; GID_LEN], |a| a.gid),
        };
        (self.reply)(response.to_cdr(), &attachment)
    }
}
