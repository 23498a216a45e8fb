//! The interactive explorer: terminal setup, the event loop, and nothing
//! numeric. Input, worker reports and a frame tick are multiplexed with
//! `select!`, so the UI thread never waits on the solver; it redraws only when
//! something changed, at most `fps` times a second.

pub mod app;
pub mod config;
pub mod error;
mod fault;
pub mod files;
pub mod keymap;
pub mod keys;
pub mod picker;
pub mod rows;
pub mod signals;
pub mod sweeps;
pub mod term;
pub mod theme;
pub mod ui;

pub use config::{Config, TuiOptions};
pub use error::ExplorerError;
pub use theme::MarkerKind;

use crate::worker::{self, Worker};
use app::{App, Effect};
use crossbeam_channel::{Receiver, select, tick, unbounded};
use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;
use ratatui::crossterm::event::{
    self, DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture,
    Event,
};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{
    Clear, ClearType, EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use std::io::{self, Stdout};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// Whether mouse capture is on, for the panic hook to undo it.
static MOUSE_CAPTURED: AtomicBool = AtomicBool::new(false);

/// Whether the explorer holds the terminal: restoring twice would clear the
/// main screen, and with it a panic's message.
static TERMINAL_TAKEN: AtomicBool = AtomicBool::new(false);

/// Puts the terminal back, once: cooked mode, main screen, no mouse capture.
fn restore_terminal() {
    if !TERMINAL_TAKEN.swap(false, Ordering::SeqCst) {
        return;
    }
    let mut out = io::stdout();
    if MOUSE_CAPTURED.swap(false, Ordering::SeqCst) {
        let _ = execute!(out, DisableMouseCapture);
    }
    // Clearing first: after the window grew, tmux 3.3 otherwise leaves rows of
    // the explorer on the main screen.
    let _ = execute!(
        out,
        DisableBracketedPaste,
        Clear(ClearType::All),
        LeaveAlternateScreen,
        ratatui::crossterm::cursor::Show
    );
    let _ = disable_raw_mode();
}

/// A panic in the UI restores the terminal before the message is printed.
/// A panic on a solver thread is caught and shown in the status line by the
/// worker, so it must neither restore the terminal nor print over the screen.
fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let on_solver = std::thread::current()
            .name()
            .is_some_and(|n| n.starts_with(worker::THREAD_PREFIX));
        if !on_solver {
            restore_terminal();
            previous(info);
        }
    }));
}

/// Restores the terminal however `run` ends.
struct TerminalGuard;

impl Drop for TerminalGuard {
    fn drop(&mut self) {
        restore_terminal();
    }
}

/// Takes the terminal over: raw mode, the alternate screen (cleared by
/// hand: `Terminal::clear` asks for the cursor position, a round trip that a
/// slow link or a bare pty may not answer in time), bracketed paste (a paste
/// arrives as one event, not as keys), the mouse if asked; and a terminal
/// that has drawn nothing yet, so the next frame is whole.
fn take_terminal(mouse: bool) -> io::Result<Terminal<CrosstermBackend<Stdout>>> {
    TERMINAL_TAKEN.store(true, Ordering::SeqCst);
    enable_raw_mode()?;
    execute!(
        io::stdout(),
        EnterAlternateScreen,
        EnableBracketedPaste,
        Clear(ClearType::All)
    )?;
    if mouse {
        execute!(io::stdout(), EnableMouseCapture)?;
        MOUSE_CAPTURED.store(true, Ordering::SeqCst);
    }
    Terminal::new(CrosstermBackend::new(io::stdout()))
}

fn setup_terminal(
    mouse: bool,
) -> Result<(TerminalGuard, Terminal<CrosstermBackend<Stdout>>), ExplorerError> {
    // (the guard first: a failure half-way is undone too)
    let guard = TerminalGuard;
    let terminal = take_terminal(mouse).map_err(ExplorerError::Setup)?;
    Ok((guard, terminal))
}

/// crossterm's `read` blocks, so input gets a thread of its own.
fn spawn_input() -> Receiver<io::Result<Event>> {
    let (tx, rx) = unbounded();
    std::thread::Builder::new()
        .name("hypoid-input".into())
        .spawn(move || {
            loop {
                let ev = event::read();
                let failed = ev.is_err();
                if tx.send(ev).is_err() || failed {
                    break;
                }
            }
        })
        .expect("spawn input thread");
    rx
}

pub fn dispatch(worker: &Worker, effects: Vec<Effect>) {
    for e in effects {
        worker.dispatch(e);
    }
}

/// Takes the terminal back after a suspension, with a whole redraw.
fn resume(
    mouse: bool,
    terminal: &mut Terminal<CrosstermBackend<Stdout>>,
) -> Result<(), ExplorerError> {
    *terminal = take_terminal(mouse).map_err(ExplorerError::Resume)?;
    Ok(())
}

/// Opens the explorer full-screen until `q`, Ctrl-C or a signal that ends
/// it. `Ok(Some(signal))`: ended by that signal, the terminal restored.
/// `Err` says why, for stderr.
pub fn run(opts: Config) -> Result<Option<i32>, ExplorerError> {
    if let Some(why) = term::refusal(|k| std::env::var(k).ok()) {
        return Err(ExplorerError::Terminal(why));
    }
    let mut app = App::load(&opts.preset)?;
    app.set_down_start(opts.down_start);
    app.chart.marker = opts.marker;
    app.keys = keymap::Keymap::with(&opts.keys).map_err(ExplorerError::Keys)?;
    let theme = opts.theme();
    install_panic_hook();
    let signals = signals::spawn().map_err(ExplorerError::Signals)?;
    let (_guard, mut terminal) = setup_terminal(opts.mouse)?;
    let fault = fault::from_env();
    let worker = fault::worker(fault);
    let input = spawn_input();
    let frame_tick = tick(Duration::from_secs(1) / opts.fps.clamp(1, 240));
    dispatch(&worker, app.restart());
    let mut dirty = true;
    while !app.quit {
        select! {
            recv(input) -> ev => match ev {
                Ok(Ok(Event::Key(k))) => {
                    fault::on_key(fault);
                    dispatch(&worker, app.on_key(&k));
                    dirty = true;
                    // raw mode turns Ctrl-Z into a key: suspend as the signal would
                    if std::mem::take(&mut app.suspend) {
                        restore_terminal();
                        signals::stop_here();
                        resume(opts.mouse, &mut terminal)?;
                    }
                }
                Ok(Ok(Event::Mouse(m))) => { dispatch(&worker, app.on_mouse(&m)); dirty = true; }
                Ok(Ok(Event::Resize(..))) => dirty = true,
                Ok(Ok(Event::Paste(text))) => { app.on_paste(&text); dirty = true; }
                Ok(Ok(_)) => {}
                Ok(Err(e)) => return Err(ExplorerError::Read(e)),
                Err(_) => return Err(ExplorerError::InputEnded),
            },
            recv(worker.reports()) -> r => {
                // take everything that is waiting, then draw once
                for report in r.into_iter().chain(worker.reports().try_iter()) {
                    let (effects, changed) = app.on_report(report);
                    dispatch(&worker, effects);
                    dirty |= changed;
                }
            },
            recv(signals) -> sig => match sig {
                Ok(signals::Signal::End(n)) => return Ok(Some(n)),
                Ok(signals::Signal::Suspend) => {
                    restore_terminal();
                    signals::stop_here();
                    resume(opts.mouse, &mut terminal)?;
                    dirty = true;
                }
                Ok(signals::Signal::Resume) => {
                    resume(opts.mouse, &mut terminal)?;
                    dirty = true;
                }
                Err(_) => {}
            },
            recv(frame_tick) -> _ => {
                // the elapsed times in the status line advance while solving
                if dirty || app.is_busy() {
                    terminal.draw(|f| ui::draw(f, &app, &theme)).map_err(ExplorerError::Draw)?;
                    dirty = false;
                }
            },
        }
    }
    Ok(None)
}
