//! `hypoid merge`: the shards of one map, checked and joined into the map
//! one run would have written, byte for byte; or the shards of `basins` or
//! `stability` (see [`crate::shards`]), told apart by their first line.

use super::{Run, emit, emit_with};
use crate::error::CliError;
use crate::map::read;
use clap::Args;
use hypoid_core::map::{Layout, SHARD_LINE, plan_merge};
use std::io::{self, Read, Seek, SeekFrom, Write};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct MergeCmd {
    /// The shard files (`hypoid map|basins|stability --shard K/N -o FILE`),
    /// in any order.
    #[arg(required = true, value_name = "SHARD")]
    pub shards: Vec<PathBuf>,
    /// Write the map to this file (`-`: standard output); a regular file is
    /// replaced atomically.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

impl Run for MergeCmd {
    fn run(&self) -> Result<(), CliError> {
        run_merge(self)
    }
}

fn run_merge(cmd: &MergeCmd) -> Result<(), CliError> {
    if let Some(kind) = crate::shards::kind_of_file(&cmd.shards[0])? {
        let paths: Vec<&std::path::Path> = cmd.shards.iter().map(PathBuf::as_path).collect();
        return emit(&cmd.output, &crate::shards::merge(&paths, kind)?);
    }
    let names: Vec<String> = cmd.shards.iter().map(|p| p.display().to_string()).collect();
    let mut layouts: Vec<Layout> = Vec::new();
    for p in &cmd.shards {
        layouts.push(read::layout(p)?.0);
    }
    let pieces = plan_merge(&names, &layouts)?;
    let first = &layouts[0];
    let head: String = first
        .meta
        .iter()
        .filter(|l| !l.starts_with(SHARD_LINE))
        .map(|l| format!("{l}\n"))
        .collect::<String>()
        + &first.header;
    let copy = |w: &mut dyn Write| -> io::Result<()> {
        w.write_all(head.as_bytes())?;
        let mut files = Vec::new();
        for p in &cmd.shards {
            files.push(read::open(p).map_err(io::Error::other)?.0);
        }
        for piece in &pieces {
            let f = &mut files[piece.file];
            f.seek(SeekFrom::Start(piece.start))?;
            let n = io::copy(&mut f.take(piece.end - piece.start), w)?;
            if n != piece.end - piece.start {
                return Err(io::Error::new(
                    io::ErrorKind::UnexpectedEof,
                    format!("{} changed while it was merged", names[piece.file]),
                ));
            }
        }
        Ok(())
    };
    emit_with(&cmd.output, copy)
}
