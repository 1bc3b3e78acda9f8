//! Service servers: a complete queryable per service; requests are queries whose payload
//! is the CDR request and whose attachment carries the client's sequence number and GID;
//! the response is the reply on the service's key with those two echoed
//! (ros2/rmw_zenoh `docs/design.md`, "Service Servers").

use std::time::Duration;

use semcell_msgs::{Message, Service};
use zenoh::Wait;

use crate::attachment::{now_ns, Attachment, GID_LEN};
use crate::RosError;

/// A service server's queryable.
pub struct ServiceServer<S> {
    queryable: zenoh::query::Queryable<zenoh::handlers::FifoChannelHandler<zenoh::query::Query>>,
    key: String,
    _type: std::marker::PhantomData<fn(S)>,
}

/// One request to a service.
pub struct Request<S: Service> {
    query: zenoh::query::Query,
    /// The decoded request, or why it could not be decoded.
    pub request: Result<S::Request, String>,
    attachment: Option<Attachment>,
    key: String,
}

impl<S: Service> ServiceServer<S> {
    pub(super) fn new(
        queryable: zenoh::query::Queryable<
            zenoh::handlers::FifoChannelHandler<zenoh::query::Query>,
        >,
        key: String,
    ) -> Self {
        Self {
            queryable,
            key,
            _type: std::marker::PhantomData,
        }
    }

    /// The data key expression.
    pub fn key(&self) -> &str {
        &self.key
    }

    /// The next request, waiting at most `timeout`.
    pub fn next(&self, timeout: Duration) -> Option<Request<S>> {
        let query = self.queryable.recv_timeout(timeout).ok().flatten()?;
        let attachment = query
            .attachment()
            .and_then(|a| Attachment::decode(&a.to_bytes()).ok());
        let request = match query.payload() {
            None => Err("the query has no payload".to_string()),
            Some(p) => S::Request::from_cdr(&p.to_bytes()).map_err(|e| e.to_string()),
        };
        Some(Request {
            query,
            request,
            attachment,
            key: self.key.clone(),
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
        self.query
            .reply(self.key.clone(), response.to_cdr())
            .attachment(attachment.encode())
            .wait()
            .map_err(|e| RosError::zenoh(format!("replying on {}", self.key), e))
    }
}
