//! The map's machinery below the commands: its rows solved over threads
//! (the pool `hypoid map`, `hypoid figure --map` and the explorer's map job
//! share) and its files read back (shards, partial maps, finished ones).

pub mod pool;
pub mod read;
