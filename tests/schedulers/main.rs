//! The recipes of docs/recipes, run as a user runs them: the Slurm job array
//! on a real one-node Slurm on this machine, the GNU parallel script on this
//! machine as its one host. The shards they write, merged, must be the map a
//! single `hypoid map` run writes, byte for byte.
//!
//! Without the schedulers installed these tests say they are skipped;
//! HYPOID_REQUIRE_SCHEDULERS=1 (as in .ci/run) makes that a failure.
//!
//! A binary of its own, not a module of `tests/integration/`: it starts
//! machine-wide daemons (munge with the key in /etc/munge, slurmctld and
//! slurmd on free ports) and waits on their jobs with deadlines, and it is
//! the one binary to leave out where Slurm is not installed (`cargo test
//! --release --test integration`).

mod sched;

use sched::slurm::{self, Slurm};
use sched::{Scratch, assert_same_bytes, path_with_hypoid, read, run, tools_or_skip};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// A small map: 5 rows of rk, 21 frequencies each.
const MAP_ARGS: [&str; 6] = [
    "--preset",
    "fig03",
    "--y",
    "rk=0.5:1.5:0.25",
    "--x",
    "omega=0.5:1.5:0.05",
];

/// Shards for the test runs (the recipes' 16 would be mostly scheduling).
const SHARDS: usize = 4;

/// The merge step, as the Slurm recipe shows it and the test runs it.
const SLURM_MERGE: &str = "hypoid merge map.*.csv -o map.csv";

fn recipe(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/recipes")
        .join(name)
}

/// `hypoid map` with the same arguments and no shard: what the merge must
/// reproduce.
fn single_run(dir: &Path) -> PathBuf {
    let out = dir.join("single.csv");
    let mut map = Command::new(env!("CARGO_BIN_EXE_hypoid"));
    map.arg("map").args(MAP_ARGS).arg("-o").arg(&out);
    let ran = run(&mut map, dir, Duration::from_secs(120));
    assert!(ran.status.success(), "the single map run: {}", ran.said());
    out
}

/// Every shard wrote its file (and no partial one is left), and the merged
/// map has every cell.
fn assert_shards_and_map(work: &Path) {
    for k in 0..SHARDS {
        let shard = work.join(format!("map.{k}.csv"));
        assert!(shard.is_file(), "shard {k} wrote no {}", shard.display());
        let partial = work.join(format!("map.{k}.csv.partial"));
        assert!(!partial.exists(), "{} is left", partial.display());
    }
    let map = read(&work.join("map.csv"));
    let lines = map.lines().filter(|l| !l.starts_with('#')).count();
    // a header, and 5 × 21 cells up and down
    assert_eq!(lines, 1 + 5 * 21 * 2, "the merged map:\n{map}");
}

#[test]
fn slurm_array_recipe_matches_the_single_run() {
    let Some(tools) = tools_or_skip("slurm", &slurm::TOOLS, "slurm-wlm munge") else {
        return;
    };
    let scratch = Scratch::new("slurm");
    let work = scratch.0.join("work");
    std::fs::create_dir_all(&work).unwrap();
    let t0 = std::time::Instant::now();
    let mut cluster = Slurm::start(&scratch.0.join("cluster"), tools);
    eprintln!("{:?}: the node is idle", t0.elapsed());
    let text = read(&recipe("slurm-map.sh"));
    assert!(
        text.contains(&format!("--wrap '{SLURM_MERGE}'")),
        "the recipe no longer shows the merge job this test runs: {SLURM_MERGE}"
    );

    // The recipe as written, with a smaller array (options given to sbatch
    // override its #SBATCH lines) and the map's arguments after the script.
    let mut sbatch = cluster.command("sbatch");
    sbatch
        .arg("--parsable")
        .arg(format!("--array=0-{}", SHARDS - 1))
        .arg(recipe("slurm-map.sh"))
        .args(MAP_ARGS)
        .current_dir(&work)
        .env("PATH", path_with_hypoid())
        .env("HYPOID_SHARDS", SHARDS.to_string());
    let array = cluster.submit(&mut sbatch, &work);
    let tasks = cluster.wait_job(&array, Duration::from_secs(180));
    eprintln!("{:?}: the array has ended", t0.elapsed());
    let logs = || {
        let tasks: String = (0..SHARDS)
            .map(|k| sched::tail(&work.join(format!("hypoid-map.{array}.{k}.log")), 20))
            .collect();
        tasks + &cluster.logs()
    };
    let mut ids: Vec<usize> = tasks
        .iter()
        .filter_map(|t| t.split(' ').find_map(|f| f.strip_prefix("ArrayTaskId=")))
        .map(|id| id.parse().unwrap())
        .collect();
    ids.sort_unstable();
    let each: Vec<usize> = (0..SHARDS).collect();
    assert_eq!(ids, each, "one task a shard:\n{tasks:#?}");
    for t in &tasks {
        assert!(
            t.contains("JobState=COMPLETED ") && t.contains("ExitCode=0:0 "),
            "a task failed: {t}\n{}",
            logs()
        );
    }

    // The merge as the recipe's dependent job; the array has ended, so it
    // starts at once (and is cancelled, not left pending, if it had failed).
    let mut merge = cluster.command("sbatch");
    merge
        .arg("--parsable")
        .arg(format!("--dependency=afterok:{array}"))
        .arg("--kill-on-invalid-dep=yes")
        .args(["--wrap", SLURM_MERGE])
        .current_dir(&work)
        .env("PATH", path_with_hypoid());
    let merge = cluster.submit(&mut merge, &work);
    let job = cluster.wait_job(&merge, Duration::from_secs(60));
    eprintln!("{:?}: the merge job has ended", t0.elapsed());
    assert!(
        job[0].contains("JobState=COMPLETED ") && job[0].contains("ExitCode=0:0 "),
        "the merge job: {}\n{}",
        job[0],
        sched::tail(&work.join(format!("slurm-{merge}.out")), 20)
    );

    assert_shards_and_map(&work);
    assert_same_bytes(&work.join("map.csv"), &single_run(&work));
}

#[test]
fn gnu_parallel_recipe_matches_the_single_run() {
    let Some(_) = tools_or_skip("GNU parallel", &["parallel"], "parallel") else {
        return;
    };
    let scratch = Scratch::new("parallel");
    let work = &scratch.0;
    // this machine as the one host, three jobs at a time
    std::fs::write(work.join("hosts.txt"), "3/:\n").unwrap();
    let mut script = Command::new("bash");
    script
        .arg(recipe("parallel-map.sh"))
        .args(MAP_ARGS)
        .current_dir(work)
        .env("PATH", path_with_hypoid())
        .env("HYPOID_SHARDS", SHARDS.to_string())
        // parallel's own default options, if the caller has any
        .env_remove("PARALLEL");
    let ran = run(&mut script, work, Duration::from_secs(180));
    assert!(ran.status.success(), "parallel-map.sh: {}", ran.said());
    assert_shards_and_map(work);
    assert_same_bytes(&work.join("map.csv"), &single_run(work));
}

/// The fenced blocks of a Markdown text: (line of the opening fence, text).
fn fenced_blocks(text: &str) -> Vec<(usize, String)> {
    let mut blocks = Vec::new();
    let mut open: Option<(usize, String)> = None;
    for (i, line) in text.lines().enumerate() {
        match &mut open {
            None if line.starts_with("```") => open = Some((i + 1, String::new())),
            None => {}
            Some(_) if line == "```" => blocks.push(open.take().unwrap()),
            Some((_, body)) => {
                body.push_str(line);
                body.push('\n');
            }
        }
    }
    blocks
}

#[test]
fn readme_carries_the_recipes_verbatim() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = read(&root.join("README.md"));
    let blocks = fenced_blocks(&readme);
    let mut drifted = Vec::new();
    for name in ["slurm-map.sh", "parallel-map.sh"] {
        let text = read(&recipe(name));
        assert!(text.starts_with("#!/bin/bash\n"), "{name}: {text}");
        if blocks.iter().any(|(_, b)| *b == text) {
            continue;
        }
        // the block most like it: the longest run of equal first lines
        let same = |b: &str| {
            b.lines()
                .zip(text.lines())
                .take_while(|(x, y)| x == y)
                .count()
        };
        let near = blocks.iter().max_by_key(|(_, b)| same(b));
        drifted.push(match near {
            Some((at, b)) if same(b) > 1 => {
                let n = same(b);
                format!(
                    "README.md's block at line {at} is not docs/recipes/{name}: \
                     from its line {} on, README has `{}` where the recipe has `{}`",
                    n + 1,
                    b.lines().nth(n).unwrap_or("(the end)"),
                    text.lines().nth(n).unwrap_or("(the end)")
                )
            }
            _ => format!(
                "README.md has no fenced block with docs/recipes/{name}: paste it whole \
                 between ```bash and ```"
            ),
        });
    }
    assert!(drifted.is_empty(), "{}", drifted.join("\n"));
}

#[test]
fn slurm_recipe_runs_one_shard_per_array_task() {
    let text = read(&recipe("slurm-map.sh"));
    let array = text
        .lines()
        .find_map(|l| l.strip_prefix("#SBATCH --array=0-"))
        .expect("an #SBATCH --array=0-N line");
    let shards = text
        .lines()
        .find_map(|l| l.strip_prefix("shards=${HYPOID_SHARDS:-"))
        .and_then(|l| l.strip_suffix('}'))
        .expect("a shards=${HYPOID_SHARDS:-N} line");
    let last: usize = array.parse().unwrap();
    assert_eq!(
        last + 1,
        shards.parse::<usize>().unwrap(),
        "--array=0-{array}"
    );
    for name in ["slurm-map.sh", "parallel-map.sh"] {
        let text = read(&recipe(name));
        assert!(text.contains("--shard \""), "{name} runs no shards");
        assert!(text.contains("$shards"), "{name} ignores the shard count");
    }
}
