#!/bin/bash
# An (rk, ω) map across hosts with GNU parallel: one job per shard (rows K,
# K+16, ...), each into its own file, spread over the hosts of hosts.txt,
# then merged into the file one `hypoid map` run writes. hosts.txt has a host
# a line: `8/node1` runs 8 jobs at a time on node1 (over ssh), `:` is this
# machine.
#
# Run it from a directory every host sees at the same path (--wd: the jobs
# start there and write their shards there), with `hypoid` on each host's
# PATH. Arguments replace the map's:
#   parallel-map.sh --preset fig03 --y rk=0.5:1.5:0.05
# Run again after a failure, it goes on from the rows each unfinished shard
# had written (--resume). (The tests run 4 shards, HYPOID_SHARDS=4, with
# hosts.txt `3/:`.)
set -euo pipefail

shards=${HYPOID_SHARDS:-16}
(($#)) || set -- --preset fig05d --y rk=0.25:2:0.05

parallel --will-cite --sshloginfile hosts.txt --wd "$PWD" --halt soon,fail=1 -q \
    hypoid map "$@" --threads 1 --resume --shard "{}/$shards" -o "map.{}.csv" \
    ::: $(seq 0 $((shards - 1)))
hypoid merge map.*.csv -o map.csv
