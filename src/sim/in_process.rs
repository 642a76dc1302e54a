//! The emulated youBot segment (a bare [`Segment`](crate::sim::esc::Segment) or the
//! whole simulated arm, [`YoubotArm`](crate::sim::YoubotArm): anything
//! [`Emulated`]) as a [`Wire`], in the same process: no privileges, no network, deterministic. Every
//! frame the master sends is processed by the segment at once and its reply queued.
//!
//! The segment is shared (`Arc<Mutex<_>>`), so a test or the control loop can move
//! its virtual clock and inject faults while the master runs.

use std::collections::VecDeque;
use std::io;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use crate::bus::io_loop::Wire;
use crate::sim::Emulated;
use crate::sim::esc::Reply;

/// The in-process wire. See the [module docs](self).
#[derive(Debug)]
pub struct InProcess<E: Emulated = crate::sim::esc::Segment> {
    segment: Arc<Mutex<E>>,
    /// Replies and when they may be received (later for an injected delay).
    replies: VecDeque<(Instant, Vec<u8>)>,
    /// A reply held back until the next one (replies out of order).
    held: Option<Vec<u8>>,
}

impl<E: Emulated> InProcess<E> {
    /// A wire to `segment`.
    pub fn new(segment: Arc<Mutex<E>>) -> InProcess<E> {
        InProcess {
            segment,
            replies: VecDeque::new(),
            held: None,
        }
    }

    /// The segment, to advance its clock or inject faults.
    pub fn segment(&self) -> Arc<Mutex<E>> {
        Arc::clone(&self.segment)
    }
}

impl<E: Emulated> Wire for InProcess<E> {
    fn send(&mut self, frame: &[u8]) -> io::Result<()> {
        let mut buf = frame.to_vec();
        let reply = self
            .segment
            .lock()
            .map_err(|_| io::Error::other("the emulated segment's lock is poisoned"))?
            .process_frame(&mut buf)
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e.to_string()))?;
        let now = Instant::now();
        let held = self.held.take();
        match reply {
            Reply::Returned => self.replies.push_back((now, buf)),
            Reply::Delayed(by) => self.replies.push_back((now + by, buf)),
            Reply::Dropped => {}
            Reply::Duplicated => {
                self.replies.push_back((now, buf.clone()));
                self.replies.push_back((now, buf));
            }
            Reply::Truncated(len) => {
                buf.truncate(len);
                self.replies.push_back((now, buf));
            }
            Reply::HeldBack => self.held = Some(buf),
        }
        // A reply held back goes after the next one.
        if let Some(h) = held {
            self.replies.push_back((now, h));
        }
        Ok(())
    }

    fn receive(&mut self, buf: &mut [u8]) -> io::Result<Option<usize>> {
        // The first reply that is due: a delayed one lets later ones pass.
        let now = Instant::now();
        let due = self.replies.iter().position(|(at, _)| *at <= now);
        match due.and_then(|i| self.replies.remove(i)).map(|(_, f)| f) {
            None => Ok(None),
            Some(f) if f.len() <= buf.len() => {
                buf[..f.len()].copy_from_slice(&f);
                Ok(Some(f.len()))
            }
            Some(f) => Err(io::Error::other(format!(
                "a {}-byte reply does not fit the {}-byte receive buffer",
                f.len(),
                buf.len()
            ))),
        }
    }
}
