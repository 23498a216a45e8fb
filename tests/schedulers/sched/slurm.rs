//! A one-node Slurm on this machine, in a folder of its own: munged (unless
//! one already answers), slurmctld and slurmd in the foreground as children
//! of the test, stopped by their PIDs when the cluster is dropped.

use super::{read, run, tail};
use std::io::Read;
use std::net::TcpListener;
use std::os::unix::fs::PermissionsExt;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The tools, in the order `Slurm::start` takes their paths.
pub const TOOLS: [&str; 8] = [
    "sbatch",
    "squeue",
    "sinfo",
    "scontrol",
    "slurmctld",
    "slurmd",
    "munged",
    "munge",
];

const MUNGE_DIR: &str = "/run/munge";
const MUNGE_KEY: &str = "/etc/munge/munge.key";

pub struct Slurm {
    dir: PathBuf,
    conf: PathBuf,
    tools: Vec<PathBuf>,
    /// Stopped in this order: slurmd, slurmctld, then munged if ours.
    daemons: Vec<(&'static str, Child)>,
}

fn tool<'a>(tools: &'a [PathBuf], name: &str) -> &'a Path {
    &tools[TOOLS.iter().position(|t| *t == name).unwrap()]
}

/// A port nobody listens on now (the default 6817/6818 may be another
/// Slurm's).
fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// uid and gid of a user, from /etc/passwd.
fn user_ids(name: &str) -> (u32, u32) {
    let passwd = std::fs::read_to_string("/etc/passwd").unwrap();
    passwd
        .lines()
        .map(|l| l.split(':').collect::<Vec<_>>())
        .find(|f| f.len() > 3 && f[0] == name)
        .map_or_else(
            || panic!("no user {name} in /etc/passwd (the munge package makes it)"),
            |f| (f[2].parse().unwrap(), f[3].parse().unwrap()),
        )
}

fn munge_answers(munge: &Path) -> bool {
    Command::new(munge)
        .args(["-n", "-o", "/dev/null"])
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Stops a daemon we started: SIGTERM, then SIGKILL after 10 s.
fn stop(name: &str, child: &mut Child) {
    if child.try_wait().ok().flatten().is_some() {
        return;
    }
    let _ = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status();
    let deadline = Instant::now() + Duration::from_secs(10);
    while Instant::now() < deadline {
        if child.try_wait().ok().flatten().is_some() {
            return;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    eprintln!("{name} (pid {}) ignored SIGTERM: killing it", child.id());
    let _ = child.kill();
    let _ = child.wait();
}

impl Slurm {
    /// Brings the cluster up in `dir` (made here) and waits for the node to
    /// be idle; panics with the daemons' logs if it does not come up.
    pub fn start(dir: &Path, tools: Vec<PathBuf>) -> Slurm {
        std::fs::create_dir_all(dir.join("state")).unwrap();
        std::fs::create_dir_all(dir.join("spool")).unwrap();
        let mut slurm = Slurm {
            dir: dir.to_path_buf(),
            conf: dir.join("slurm.conf"),
            tools,
            daemons: Vec::new(),
        };
        // dropped on a panic below: what started is stopped
        slurm.start_munge();
        slurm.write_conf();
        for daemon in ["slurmctld", "slurmd"] {
            let _ = std::fs::remove_file(dir.join(format!("{daemon}.pid")));
            let out = std::fs::File::create(dir.join(format!("{daemon}.out"))).unwrap();
            let child = Command::new(tool(&slurm.tools, daemon))
                .arg("-D")
                .env("SLURM_CONF", &slurm.conf)
                .stdin(Stdio::null())
                .stdout(out.try_clone().unwrap())
                .stderr(out)
                .spawn()
                .unwrap_or_else(|e| panic!("cannot start {daemon}: {e}"));
            slurm.daemons.insert(0, (daemon, child));
        }
        slurm.wait_idle(Duration::from_secs(30));
        slurm
    }

    /// munged as the munge user, unless one already answers on the default
    /// socket (then it is left alone, before and after).
    fn start_munge(&mut self) {
        let munge = tool(&self.tools, "munge").to_path_buf();
        if munge_answers(&munge) {
            return;
        }
        let (uid, gid) = user_ids("munge");
        std::fs::create_dir_all(MUNGE_DIR).unwrap();
        std::os::unix::fs::chown(MUNGE_DIR, Some(uid), Some(gid)).unwrap();
        if !Path::new(MUNGE_KEY).exists() {
            // what `mungekey` makes: random bytes only munge may read
            let mut key = vec![0; 1024];
            let mut random = std::fs::File::open("/dev/urandom").unwrap();
            random.read_exact(&mut key).unwrap();
            std::fs::write(MUNGE_KEY, key).unwrap();
            std::os::unix::fs::chown(MUNGE_KEY, Some(uid), Some(gid)).unwrap();
            std::fs::set_permissions(MUNGE_KEY, std::fs::Permissions::from_mode(0o400)).unwrap();
        }
        let _ = std::fs::remove_file(Path::new(MUNGE_DIR).join("munged.pid"));
        let log = self.dir.join("munged.out");
        let out = std::fs::File::create(&log).unwrap();
        let child = Command::new(tool(&self.tools, "munged"))
            .arg("-F")
            .uid(uid)
            .gid(gid)
            .stdin(Stdio::null())
            .stdout(out.try_clone().unwrap())
            .stderr(out)
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start munged: {e}"));
        self.daemons.push(("munged", child));
        let deadline = Instant::now() + Duration::from_secs(10);
        while !munge_answers(&munge) {
            let exited = self.daemons[0].1.try_wait().unwrap();
            assert!(
                !(exited.is_some() || Instant::now() > deadline),
                "munged did not come up ({exited:?}):\n{}",
                read(&log)
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn write_conf(&self) {
        // `slurmd -C` prints this machine's node line: CPUs, sockets, memory
        let probe = Command::new(tool(&self.tools, "slurmd"))
            .arg("-C")
            .output()
            .unwrap();
        let probe = String::from_utf8_lossy(&probe.stdout);
        let node = probe
            .lines()
            .find(|l| l.starts_with("NodeName="))
            .unwrap_or_else(|| panic!("no NodeName line in `slurmd -C`:\n{probe}"));
        let name = node["NodeName=".len()..].split(' ').next().unwrap();
        let d = self.dir.display();
        let conf = format!(
            "# a one-node cluster for tests/schedulers.rs\n\
             ClusterName=hypoid-test\n\
             SlurmctldHost={name}(127.0.0.1)\n\
             SlurmctldPort={ctld_port}\n\
             SlurmdPort={slurmd_port}\n\
             SlurmUser=root\n\
             SlurmdUser=root\n\
             AuthType=auth/munge\n\
             StateSaveLocation={d}/state\n\
             SlurmdSpoolDir={d}/spool\n\
             SlurmctldPidFile={d}/slurmctld.pid\n\
             SlurmdPidFile={d}/slurmd.pid\n\
             SlurmctldLogFile={d}/slurmctld.log\n\
             SlurmdLogFile={d}/slurmd.log\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             MpiDefault=none\n\
             SchedulerParameters=batch_sched_delay=0\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             ReturnToService=2\n\
             MailProg=/bin/true\n\
             {node} NodeAddr=127.0.0.1 State=UNKNOWN\n\
             PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n",
            ctld_port = free_port(),
            slurmd_port = free_port(),
        );
        std::fs::write(&self.conf, conf).unwrap();
    }

    /// A Slurm client command for this cluster.
    pub fn command(&self, name: &str) -> Command {
        let mut cmd = Command::new(tool(&self.tools, name));
        cmd.env("SLURM_CONF", &self.conf);
        cmd
    }

    /// The daemons' logs, for a failure message.
    pub fn logs(&self) -> String {
        [
            "munged.out",
            "slurmctld.log",
            "slurmd.log",
            "slurmctld.out",
            "slurmd.out",
        ]
        .iter()
        .map(|f| self.dir.join(f))
        .filter(|p| p.exists())
        .map(|p| tail(&p, 40))
        .collect()
    }

    fn check_daemons(&mut self, what: &str) {
        for (name, child) in &mut self.daemons {
            if let Some(status) = child.try_wait().unwrap() {
                let name = *name;
                panic!("{name} exited ({status}) {what}\n{}", self.logs());
            }
        }
    }

    fn wait_idle(&mut self, timeout: Duration) {
        let deadline = Instant::now() + timeout;
        loop {
            self.check_daemons("while the node came up");
            let mut sinfo = self.command("sinfo");
            sinfo.args(["--noheader", "--Node", "--format=%T"]);
            let state = run(&mut sinfo, &self.dir, Duration::from_secs(10));
            if state.status.success() && state.stdout.trim() == "idle" {
                return;
            }
            assert!(
                Instant::now() <= deadline,
                "the node is not idle after {timeout:?}: sinfo {}\n{}",
                state.said(),
                self.logs()
            );
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// Submits with sbatch, which has `--parsable` among its options, and
    /// returns the job id.
    pub fn submit(&mut self, sbatch: &mut Command, dir: &Path) -> String {
        let ran = run(sbatch, dir, Duration::from_secs(30));
        // `jobid` or `jobid;cluster`
        let id = ran.stdout.trim().split(';').next().unwrap().to_string();
        assert!(
            ran.status.success() && id.parse::<u64>().is_ok(),
            "sbatch --parsable: {}\n{}",
            ran.said(),
            self.logs()
        );
        id
    }

    /// Waits for every task of job `id` to end and returns scontrol's record
    /// of each (one line a task); panics at the deadline.
    pub fn wait_job(&mut self, id: &str, timeout: Duration) -> Vec<String> {
        let deadline = Instant::now() + timeout;
        loop {
            self.check_daemons(&format!("while job {id} ran"));
            let mut show = self.command("scontrol");
            show.args(["--oneliner", "show", "job", id]);
            let ran = run(&mut show, &self.dir, Duration::from_secs(10));
            let records: Vec<String> = ran.stdout.lines().map(String::from).collect();
            let ended = |r: &String| {
                let state = r.split(' ').find_map(|f| f.strip_prefix("JobState="));
                !matches!(
                    state,
                    None | Some("PENDING" | "RUNNING" | "CONFIGURING" | "COMPLETING" | "SUSPENDED")
                )
            };
            if ran.status.success() && !records.is_empty() && records.iter().all(ended) {
                return records;
            }
            if Instant::now() > deadline {
                let mut queue = self.command("squeue");
                let queue = run(&mut queue, &self.dir, Duration::from_secs(10));
                panic!(
                    "job {id} not done after {timeout:?}:\n{}\nsqueue: {}\n{}",
                    ran.said(),
                    queue.said(),
                    self.logs()
                );
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    }
}

impl Drop for Slurm {
    fn drop(&mut self) {
        for (name, child) in &mut self.daemons {
            stop(name, child);
        }
    }
}
