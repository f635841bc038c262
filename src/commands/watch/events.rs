//! The event loop: the file watcher (the OS's or polling), the events the
//! daemon reacts to, and the loop that turns one into the other until
//! shutdown.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use notify::{EventKindMask, PollWatcher, RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{
    DebounceEventResult, Debouncer, NoCache, RecommendedCache, new_debouncer_opt,
};

use super::WatchOptions;
use super::daemon::Daemon;
use super::settle::Settle;
use super::status::log;
use crate::error::{Error, Result};

/// The longest wait for events before the loop looks around again (drop
/// folder gone or back, retries due, shutdown).
const TICK: Duration = Duration::from_millis(50);

/// What the daemon reacts to.
#[derive(Debug, PartialEq)]
pub(super) enum Event {
    /// The drop folder was deleted and is back: it is watched again, and
    /// everything in it is looked at.
    DropFolderBack,
    /// Events were lost: look at everything again.
    Rescan,
    /// These paths changed (a debounced burst).
    Changed(BTreeSet<PathBuf>),
    /// Nothing happened within the wait.
    Quiet,
    /// Files still being written may be due for a re-check.
    RetryDue,
}

/// The watcher behind the debouncer: the OS's or polling.
pub(super) enum Watcher {
    Native(Debouncer<RecommendedWatcher, RecommendedCache>),
    Poll(Debouncer<PollWatcher, NoCache>),
}

impl Watcher {
    /// A watcher for `options` that sends its debounced bursts to `tx`.
    pub(super) fn new(
        options: &WatchOptions,
        tx: mpsc::Sender<DebounceEventResult>,
    ) -> notify::Result<Self> {
        let config = notify_debouncer_full::Config::default().with_timeout(options.debounce);
        Ok(match options.poll {
            None => Watcher::Native(new_debouncer_opt::<_, RecommendedWatcher, _>(
                config,
                tx,
                RecommendedCache::new(),
            )?),
            Some(interval) => {
                let notify_config = notify::Config::default()
                    .with_poll_interval(interval.max(Duration::from_millis(1)))
                    .with_event_kinds(EventKindMask::CORE);
                let config = config.with_notify_config(notify_config);
                Watcher::Poll(new_debouncer_opt::<_, PollWatcher, _>(config, tx, NoCache)?)
            }
        })
    }

    pub(super) fn watch(&mut self, path: &Path) -> notify::Result<()> {
        match self {
            Watcher::Native(d) => d.watch(path, RecursiveMode::Recursive),
            Watcher::Poll(d) => d.watch(path, RecursiveMode::Recursive),
        }
    }

    /// Watches `path` again after it was deleted and recreated: the OS
    /// dropped its watch with the folder.
    fn rearm(&mut self, path: &Path) -> notify::Result<()> {
        let _ = match self {
            Watcher::Native(d) => d.unwatch(path),
            Watcher::Poll(d) => d.unwatch(path),
        };
        self.watch(path)
    }
}

/// Folds the debounced results received within `wait` into one event
/// (`None`: the watcher stopped). Watcher errors are logged.
fn receive(rx: &mpsc::Receiver<DebounceEventResult>, wait: Duration) -> Option<Event> {
    let mut touched: BTreeSet<PathBuf> = BTreeSet::new();
    let mut rescan = false;
    let mut take = |result: DebounceEventResult| match result {
        Ok(events) => {
            for e in events {
                rescan |= e.need_rescan();
                touched.extend(e.event.paths.iter().cloned());
            }
        }
        Err(errors) => {
            for e in errors {
                log(&format!("watcher error: {e}"));
            }
        }
    };
    match rx.recv_timeout(wait) {
        Ok(result) => {
            take(result);
            while let Ok(more) = rx.try_recv() {
                take(more);
            }
        }
        Err(mpsc::RecvTimeoutError::Timeout) => {}
        Err(mpsc::RecvTimeoutError::Disconnected) => return None,
    }
    Some(if rescan {
        Event::Rescan
    } else if touched.is_empty() {
        Event::Quiet
    } else {
        Event::Changed(touched)
    })
}

impl Daemon<'_> {
    /// Reacts to one event.
    fn handle(&mut self, event: Event, shutdown: &AtomicBool) {
        match event {
            Event::DropFolderBack => {
                log("the drop folder is back; watching it again");
                self.rescan(shutdown);
            }
            Event::Rescan => self.rescan(shutdown),
            Event::Changed(touched) => self.changed(&touched, shutdown),
            Event::Quiet => {}
            Event::RetryDue => self.retry_due(shutdown),
        }
    }
}

/// Builds every lineage, then reacts to events until `shutdown` is set.
pub(super) fn run(
    daemon: &mut Daemon,
    watcher: &mut Watcher,
    rx: &mpsc::Receiver<DebounceEventResult>,
    options: &WatchOptions,
    shutdown: &AtomicBool,
) -> Result<()> {
    daemon.start(shutdown);
    let mut armed = true;
    let mut settle = Settle::default();
    while !shutdown.load(Ordering::SeqCst) {
        // A deleted drop folder takes its watch with it: watch it again
        // once it is back.
        if !daemon.drop_abs.is_dir() {
            armed = false;
        } else if !armed && watcher.rearm(&daemon.drop_abs).is_ok() {
            armed = true;
            daemon.handle(Event::DropFolderBack, shutdown);
        }
        let now = Instant::now();
        let wait = daemon
            .next_retry()
            .map_or(TICK, |t| t.saturating_duration_since(now))
            .min(TICK);
        let Some(event) = receive(rx, wait) else {
            return Err(Error::System(format!(
                "the watcher of {} stopped; restart kindred watch",
                options.drop_dir.display()
            )));
        };
        // Changes wait for the end of an export in progress (settle.rs).
        match event {
            Event::Changed(touched) => settle.add(touched, Instant::now()),
            other => daemon.handle(other, shutdown),
        }
        if let Some(touched) = settle.take(Instant::now(), options.settle) {
            daemon.handle(Event::Changed(touched), shutdown);
        }
        daemon.handle(Event::RetryDue, shutdown);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quiet_wait_is_quiet() {
        let (tx, rx) = mpsc::channel::<DebounceEventResult>();
        assert_eq!(receive(&rx, Duration::from_millis(1)), Some(Event::Quiet));
        drop(tx);
        assert_eq!(receive(&rx, Duration::from_millis(1)), None);
    }

    #[test]
    fn a_burst_is_one_change_and_lost_events_a_rescan() {
        use notify::event::{Event as NotifyEvent, EventKind, Flag, ModifyKind};
        use notify_debouncer_full::DebouncedEvent;
        let (tx, rx) = mpsc::channel::<DebounceEventResult>();
        let event = |path: &str| {
            DebouncedEvent::new(
                NotifyEvent::new(EventKind::Modify(ModifyKind::Any)).add_path(PathBuf::from(path)),
                Instant::now(),
            )
        };
        tx.send(Ok(vec![event("/d/a.toml")])).unwrap();
        tx.send(Ok(vec![event("/d/b.glb"), event("/d/a.toml")]))
            .unwrap();
        let expected: BTreeSet<PathBuf> = ["/d/a.toml", "/d/b.glb"].map(PathBuf::from).into();
        assert_eq!(
            receive(&rx, Duration::from_millis(1)),
            Some(Event::Changed(expected))
        );
        let mut lost = event("/d");
        lost.event = lost.event.set_flag(Flag::Rescan);
        tx.send(Ok(vec![event("/d/a.toml"), lost])).unwrap();
        assert_eq!(receive(&rx, Duration::from_millis(1)), Some(Event::Rescan));
    }
}
