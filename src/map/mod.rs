//! The map's files read back (shards, partial maps, finished ones); its
//! rows are solved by the core's `map::pool`, which `hypoid map`, `hypoid
//! figure --map`, the explorer's map job and Python share.

pub mod read;
