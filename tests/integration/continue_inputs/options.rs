//! Every numeric option of every subcommand, walked in the clap commands.

use super::run::{hypoid, scratch};
use clap::Args;
use std::any::TypeId;

/// Every subcommand's arguments, as the binary builds them (its `Cli` puts
/// these structs under these names).
fn commands() -> Vec<clap::Command> {
    use hypoid::commands as c;
    use hypoid::tui;
    let named =
        |name: &'static str, f: fn(clap::Command) -> clap::Command| f(clap::Command::new(name));
    vec![
        named("tui", tui::TuiOptions::augment_args),
        named("sweep", c::SweepCmd::augment_args),
        named("continue", c::ContinueCmd::augment_args),
        named("boundaries", c::BoundariesCmd::augment_args),
        named("map", c::MapCmd::augment_args),
        named("attractors", c::AttractorsCmd::augment_args),
        named("basins", c::BasinsCmd::augment_args),
        named("stability", c::StabilityCmd::augment_args),
        named("merge", c::MergeCmd::augment_args),
        named("figure", c::FigureCmd::augment_args),
        named("trace", c::TraceCmd::augment_args),
        named("waterfall", c::WaterfallCmd::augment_args),
        named("bench", c::BenchCmd::augment_args),
        named("reproduce", c::ReproduceCmd::augment_args),
    ]
}

/// Subcommands with no options of their own beyond these (no numbers).
const WITHOUT_NUMBERS: [&str; 4] = ["presets", "completions", "man", "help"];

/// Whether an argument's value is a number (its parser's type; `--settle`
/// is `auto` or a number).
fn takes_a_number(arg: &clap::Arg) -> bool {
    let t = arg.get_value_parser().type_id();
    [
        TypeId::of::<f64>(),
        TypeId::of::<u8>(),
        TypeId::of::<u16>(),
        TypeId::of::<u32>(),
        TypeId::of::<u64>(),
        TypeId::of::<usize>(),
        TypeId::of::<i64>(),
        TypeId::of::<hypoid_core::Settle>(),
    ]
    .iter()
    .any(|id| t == *id)
}

/// What a subcommand needs besides the flag under test to reach its checks.
fn required(sub: &str, out: &str) -> Vec<String> {
    let v: &[&str] = match sub {
        "trace" | "attractors" | "basins" => &["--omega", "0.8"],
        "boundaries" => &["--param", "rk", "--from", "0.3", "--to", "1"],
        "map" => &["--y", "rk=1:1.1:0.1"],
        "figure" | "reproduce" => &["-o", out],
        _ => &[],
    };
    v.iter().map(std::string::ToString::to_string).collect()
}

/// Every option of every subcommand that takes a number takes `-1` and
/// `-1e-8` as its value (never clap's "unexpected argument '-1' found") and
/// refuses them with exit 2 and a message that names the flag.
#[test]
fn every_numeric_option_takes_a_negative_number_and_refuses_it_by_name() {
    let dir = scratch("negative");
    let out = dir.join("out.svg");
    let out = out.to_str().unwrap();
    // the binary's subcommands are all walked here
    let (_, help, _) = hypoid(&["--help"]);
    let listed: Vec<&str> = help
        .split("Commands:")
        .nth(1)
        .unwrap()
        .split("Options:")
        .next()
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    let walked: Vec<clap::Command> = commands();
    for name in &listed {
        assert!(
            walked.iter().any(|c| c.get_name() == *name) || WITHOUT_NUMBERS.contains(name),
            "subcommand {name} is not walked"
        );
    }
    let mut checked = 0;
    for cmd in &walked {
        let sub = cmd.get_name();
        for arg in cmd.get_arguments().filter(|a| takes_a_number(a)) {
            let long = format!("--{}", arg.get_long().expect("numeric options are long"));
            let mut args: Vec<String> = vec![sub.to_string()];
            let req = required(sub, out);
            // (a required flag under test is given -1 instead)
            let mut i = 0;
            while i < req.len() {
                if req[i] == long {
                    i += 2;
                    continue;
                }
                args.push(req[i].clone());
                i += 1;
            }
            for v in ["-1", "-1e-8"] {
                let mut args = args.clone();
                args.extend([long.clone(), v.into()]);
                let a: Vec<&str> = args.iter().map(String::as_str).collect();
                let (code, _, err) = hypoid(&a);
                assert!(!err.contains("unexpected argument"), "{a:?}: {err}");
                assert_eq!(code, 2, "{a:?}: {err}");
                assert!(err.contains(&long), "{a:?} does not name {long}: {err}");
            }
            checked += 1;
        }
    }
    // the explorer's options also stand without a subcommand
    let (code, _, err) = hypoid(&["--fps", "-1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--fps"), "{err}");
    assert!(!out_exists(out), "nothing is written");
    // every subcommand has a few: sweep alone has 13
    assert!(checked > 40, "{checked} options checked");
}

fn out_exists(p: &str) -> bool {
    std::path::Path::new(p).exists()
}
