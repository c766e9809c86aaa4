//! `cargo run --release -p faultline-peers [-- OPTIONS]`: times faultline and the k crate
//! in-process on the Panda URDF, runs the compiled Pinocchio benchmark
//! (`benches/peers/.build/pinocchio-bench`, made by `benches/peers/run.sh`) if it is there,
//! checks that the three compute the same numbers, and prints the table of ratios and a
//! JSON report. FK and FK + Jacobian are also timed against k in alternating samples, whose
//! per-pair ratio a shared machine's drifting speed does not move. Options: `--rounds R`
//! (9; faultline, k, Pinocchio, again), `--samples N` (15 per round), `--sample-ms T` (2),
//! `--warmup-ms T` (50, per case and round), `--configs N` (64), `--pinocchio PATH`,
//! `--json PATH` (also write the JSON there).

use std::collections::BTreeMap;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;

use faultline_composite::{JointErrors, LocalChain};
use faultline_kinematics::{Chain, Frames};
use faultline_measures::{
    multi_object_measures, multi_object_measures_from_q, EuclideanDistance, MeasureScratch, Measures,
    PathLength, Phi,
};
use faultline_peers::{
    configurations, k_arm, panda_urdf, repo, time_case, time_pair, Faultline, Ratios, Stats, Timing,
};
use nalgebra::{Matrix6xX, Point3};
use serde_json::{json, Value};

type Res<T> = Result<T, Box<dyn std::error::Error>>;

struct Args {
    timing: Timing,
    rounds: usize,
    configs: usize,
    pinocchio: PathBuf,
    json: Option<PathBuf>,
}

fn parse_args() -> Res<Args> {
    let mut a = Args {
        timing: Timing { sample_ns: 2e6, samples: 15, warmup_ns: 5e7 },
        rounds: 9,
        configs: 64,
        pinocchio: repo().join("benches/peers/.build/pinocchio-bench"),
        json: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value"));
        match flag.as_str() {
            "--samples" => a.timing.samples = value()?.parse()?,
            "--sample-ms" => a.timing.sample_ns = value()?.parse::<f64>()? * 1e6,
            "--warmup-ms" => a.timing.warmup_ns = value()?.parse::<f64>()? * 1e6,
            "--rounds" => a.rounds = value()?.parse::<usize>()?.max(1),
            "--configs" => a.configs = value()?.parse::<usize>()?.max(1),
            "--pinocchio" => a.pinocchio = value()?.into(),
            "--json" => a.json = Some(value()?.into()),
            "-h" | "--help" => {
                println!("options: --rounds R --samples N --sample-ms T --warmup-ms T --configs N --pinocchio PATH --json PATH");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown option {flag} (--help)").into()),
        }
    }
    Ok(a)
}

/// The CPU model and core count, as lscpu reports them.
fn machine() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(0);
    let rustc = Command::new("rustc")
        .arg("--version")
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default();
    format!(
        "{model}, {cores} cores available, {}; {rustc}; faultline's hot loops: {} (k and Pinocchio: as built)",
        std::env::consts::ARCH,
        faultline_kinematics::vector::instruction_set()
    )
}

/// The 1-, 5- and 15-minute load averages (other work on a shared machine).
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

/// The version of package `name` in the workspace's Cargo.lock.
fn locked_version(name: &str) -> String {
    let lock = std::fs::read_to_string(repo().join("Cargo.lock")).unwrap_or_default();
    let mut lines = lock.lines();
    while let Some(l) = lines.next() {
        if l.trim() == format!("name = \"{name}\"") {
            if let Some(v) = lines.next().and_then(|v| v.trim().strip_prefix("version = ")) {
                return v.trim_matches('"').to_string();
            }
        }
    }
    "?".into()
}

fn max_abs_diff(a: impl IntoIterator<Item = f64>, b: impl IntoIterator<Item = f64>) -> f64 {
    a.into_iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(f64::MIN_POSITIVE)).fold(0.0, f64::max)
}

fn ns(v: Option<f64>) -> String {
    v.map_or("–".to_string(), |v| format!("{v:.0}"))
}

fn x(v: Option<f64>) -> String {
    v.map_or("–".to_string(), |v| format!("{v:.2}×"))
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().map(|a| a.iter().filter_map(Value::as_f64).collect()).unwrap_or_default()
}

fn main() -> Res<()> {
    let args = parse_args()?;
    let urdf = panda_urdf();
    let fl = Faultline::load(&urdf)?;
    let arm = k_arm(&urdf)?;
    let n = fl.chain.dof();
    let qs = configurations(&fl.chain, args.configs);
    let nq = qs.len();

    // Every library's numbers at every configuration: hand position, 6×7 hand Jacobian
    // (linear rows first, base axes) and faultline's δ̂ (q̃ = 1, path length).
    let mut frames = Frames::new(&fl.chain);
    let mut jac = Matrix6xX::zeros(n);
    let mut fl_values = Vec::new();
    let (mut k_dp, mut k_dj) = (0.0f64, 0.0f64);
    for q in &qs {
        frames.update(&fl.chain, q)?;
        let p = Point3::from(frames.tool_pose().translation.vector);
        frames.jacobian_into(n, &p, &mut jac)?;
        arm.set_joint_positions(q)?;
        let kp = arm.end_transform().translation.vector;
        let kj = k::jacobian(&arm);
        k_dp = k_dp.max(max_abs_diff(p.coords.iter().copied(), kp.iter().copied()));
        k_dj = k_dj.max(max_abs_diff(
            (0..6).flat_map(|r| (0..n).map(move |c| (r, c))).map(|(r, c)| jac[(r, c)]),
            (0..6).flat_map(|r| (0..n).map(move |c| (r, c))).map(|(r, c)| kj[(r, c)]),
        ));
        fl_values.push((p, jac.clone(), fl.delta_hat(q, &PathLength, 1.0)?));
    }

    // The timings, in rounds (faultline, k, Pinocchio, then again), so that a change of the
    // load of a shared machine falls on all three.
    let t = &args.timing;
    let errors = JointErrors::new(vec![1.0; n], vec![0.0; n * n])?;
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let all_frames: Vec<Frames> = qs.iter().map(|q| Frames::at(&fl.chain, q)).collect::<Result<_, _>>()?;
    let load_before = load_average();
    let mut rounds: BTreeMap<String, Vec<Stats>> = BTreeMap::new();
    let mut pin: Option<(Value, String)> = None;
    let mut paired: BTreeMap<&str, Vec<f64>> = BTreeMap::new();
    for round in 1..=args.rounds {
        let mut put = |name: &str, s: Stats| rounds.entry(name.to_string()).or_default().push(s);
        put("faultline.fk", time_case(|k| faultline_fk(&mut frames, &fl.chain, &qs[k]), nq, t));
        put(
            "faultline.fk_jacobian",
            time_case(|k| faultline_fk_jacobian(&mut frames, &fl.chain, &qs[k], &mut jac), nq, t),
        );
        put(
            "faultline.fk_delta_values",
            time_case(
                |k| {
                    frames.update(&fl.chain, black_box(&qs[k])).unwrap();
                    multi_object_measures(&frames, &fl.links, &PathLength, &errors, &mut ws, &mut out)
                        .unwrap();
                    black_box(out.value[0]);
                },
                nq,
                t,
            ),
        );
        let local = LocalChain::new(&fl.chain);
        put(
            "faultline.delta_values_at",
            time_case(
                |k| {
                    multi_object_measures_from_q(
                        &local,
                        black_box(&qs[k]),
                        &fl.links,
                        &PathLength,
                        &errors,
                        &mut ws,
                        &mut out,
                    )
                    .unwrap();
                    black_box(out.value[0]);
                },
                nq,
                t,
            ),
        );
        for (name, phi) in [
            ("faultline.delta_values", &PathLength as &dyn Phi),
            ("faultline.delta_values_euclidean", &EuclideanDistance),
        ] {
            put(
                name,
                time_case(
                    |k| {
                        multi_object_measures(
                            black_box(&all_frames[k]),
                            &fl.links,
                            phi,
                            &errors,
                            &mut ws,
                            &mut out,
                        )
                        .unwrap();
                        black_box(out.value[0]);
                    },
                    nq,
                    t,
                ),
            );
        }
        put("k.fk", time_case(|k| k_fk(&arm, &qs[k]), nq, t));
        put("k.fk_jacobian", time_case(|k| k_fk_jacobian(&arm, &qs[k]), nq, t));
        // faultline and k again, in alternating samples: the ratio within each pair
        let pairs =
            time_pair(|k| faultline_fk(&mut frames, &fl.chain, &qs[k]), |k| k_fk(&arm, &qs[k]), nq, t);
        paired.entry("fk").or_default().extend(pairs);
        let pairs = time_pair(
            |k| faultline_fk_jacobian(&mut frames, &fl.chain, &qs[k], &mut jac),
            |k| k_fk_jacobian(&arm, &qs[k]),
            nq,
            t,
        );
        paired.entry("fk_jacobian").or_default().extend(pairs);
        // Pinocchio (C++), when run.sh has built it.
        if let Some((report, flags)) = run_pinocchio(&args, &urdf, &qs)? {
            for (name, v) in report["cases"].as_object().into_iter().flatten() {
                put(&format!("pinocchio.{name}"), Stats::from_json(v).ok_or("bad Pinocchio report")?);
            }
            pin.get_or_insert((report, flags));
        }
        eprintln!("round {round}/{} done", args.rounds);
    }
    let stats: BTreeMap<String, Stats> = rounds.iter().map(|(k, v)| (k.clone(), Stats::pooled(v))).collect();
    let paired: BTreeMap<&str, Ratios> = paired.iter().map(|(k, v)| (*k, Ratios::of(v))).collect();
    let get = |name: &str| stats.get(name).copied();

    // Checks: Pinocchio's numbers against faultline's.
    let mut checks = json!({
        "k_vs_faultline_hand_position_max_abs": k_dp,
        "k_vs_faultline_hand_jacobian_max_abs": k_dj,
    });
    if let Some((p, _)) = &pin {
        let vals = p["values"].as_array().cloned().unwrap_or_default();
        let (mut dp, mut dj, mut dd) = (0.0f64, 0.0f64, 0.0f64);
        for ((pf, jf, df), v) in fl_values.iter().zip(&vals) {
            dp = dp.max(max_abs_diff(pf.coords.iter().copied(), numbers(&v["hand_position"])));
            let jp = numbers(&v["jacobian"]);
            dj = dj.max(max_abs_diff((0..6 * n).map(|i| jf[(i / n, i % n)]), jp));
            dd = dd.max(max_rel_diff(df, &numbers(&v["crba_diagonal"])));
        }
        checks["pinocchio_configurations_compared"] = json!(vals.len().min(nq));
        checks["pinocchio_vs_faultline_hand_position_max_abs"] = json!(dp);
        checks["pinocchio_vs_faultline_hand_jacobian_max_abs"] = json!(dj);
        checks["pinocchio_crba_diagonal_vs_faultline_delta_hat_max_rel"] = json!(dd);
    }
    let reference = reference_check(&fl)?;
    if let Some(r) = &reference {
        checks["reference_file"] = r.clone();
    }

    // The table: (case, faultline, k, Pinocchio, the Pinocchio function).
    let rows: [(&str, &str, Option<&str>, &str, &str); 6] = [
        (
            "FK (hand pose)",
            "faultline.fk",
            Some("k.fk"),
            "pinocchio.fk",
            "forwardKinematics + updateFramePlacement",
        ),
        (
            "FK + hand Jacobian (6×7)",
            "faultline.fk_jacobian",
            Some("k.fk_jacobian"),
            "pinocchio.fk_jacobian",
            "computeFrameJacobian",
        ),
        (
            "FK + hand Jacobian",
            "faultline.fk_jacobian",
            None,
            "pinocchio.joint_jacobians",
            "computeJointJacobians",
        ),
        ("FK + all-joint δ̂", "faultline.fk_delta_values", None, "pinocchio.crba", "crba"),
        ("all-joint δ̂ straight from q", "faultline.delta_values_at", None, "pinocchio.crba", "crba"),
        ("all-joint δ̂ (frames given)", "faultline.delta_values", None, "pinocchio.crba", "crba"),
    ];
    let machine = format!("{}; load average {load_before} before, {} after", machine(), load_average());
    let k_version = locked_version("k");
    let pin_version = pin.as_ref().and_then(|(p, _)| p["version"].as_str().map(String::from));
    let flags = pin.as_ref().map(|(_, f)| f.clone());
    println!("machine: {machine}");
    println!(
        "faultline {} (release profile), k {k_version}, Pinocchio {} ({}); Panda {} → {}, n = {n}, {nq} configurations cycled",
        env!("CARGO_PKG_VERSION"),
        pin_version.as_deref().unwrap_or("not run"),
        flags.as_deref().unwrap_or("run benches/peers/run.sh to build it"),
        faultline_peers::BASE,
        faultline_peers::TIP,
    );
    println!(
        "{} rounds × {} samples of ~{:.1} ms per case; speed-up = peer ns / faultline ns (> 1: faultline faster)",
        args.rounds,
        t.samples,
        t.sample_ns / 1e6
    );
    let at = |name: &str, median: bool| get(name).map(|s| if median { s.median_ns } else { s.min_ns });
    for (median, what) in [(true, "median of the rounds' medians"), (false, "fastest sample")] {
        println!("\nns per call, {what}:\n");
        println!("| case | faultline ns | k ns | Pinocchio ns (function) | speed-up vs k | speed-up vs Pinocchio |");
        println!("|---|---:|---:|---:|---:|---:|");
        for (case, ours, k, p, pin_fn) in &rows {
            let o = at(ours, median).unwrap_or(f64::NAN);
            let kv = k.and_then(|k| at(k, median));
            let pv = at(p, median);
            println!(
                "| {case} | {o:.0} | {} | {} ({pin_fn}) | {} | {} |",
                ns(kv),
                ns(pv),
                x(kv.map(|v| v / o)),
                x(pv.map(|v| v / o))
            );
        }
    }
    let med = |name: &str| at(name, true);
    println!(
        "\nfaultline δ̂ with the Euclidean φ (frames given): {} ns; Pinocchio forwardKinematics alone: {} ns",
        ns(med("faultline.delta_values_euclidean")),
        ns(med("pinocchio.fk_joints"))
    );
    println!("\nk / faultline in alternating samples (each pair within ~2 sample lengths), median (min–max) over the pairs:");
    for (name, what) in [("fk", "FK (hand pose)"), ("fk_jacobian", "FK + hand Jacobian (6×7)")] {
        if let Some(r) = paired.get(name) {
            println!("  {what}: {:.2}× ({:.2}–{:.2}×, {} pairs)", r.median, r.min, r.max, r.pairs);
        }
    }
    let target = |peer: Option<f64>, ours: Option<f64>, need: f64| match (peer, ours) {
        (Some(p), Some(o)) => format!("{:.2}× ({})", p / o, if p / o >= need { "met" } else { "NOT met" }),
        _ => "not run".into(),
    };
    println!(
        "issue 12 targets (medians): FK + Jacobian ≥ 5× faster than k: {} (paired samples: {}); all-joint δ̂ faster than Pinocchio's crba: FK + δ̂ {}, δ̂ alone (frames given) {}, δ̂ straight from q {}",
        target(med("k.fk_jacobian"), med("faultline.fk_jacobian"), 5.0),
        target(paired.get("fk_jacobian").map(|r| r.median), Some(1.0), 5.0),
        target(med("pinocchio.crba"), med("faultline.fk_delta_values"), 1.0),
        target(med("pinocchio.crba"), med("faultline.delta_values"), 1.0),
        target(med("pinocchio.crba"), med("faultline.delta_values_at"), 1.0),
    );
    println!("checks: {}", serde_json::to_string(&checks)?);

    let section = |prefix: &str| -> Value {
        stats
            .iter()
            .filter_map(|(k, v)| k.strip_prefix(prefix).map(|name| (name.to_string(), v.json())))
            .collect::<serde_json::Map<_, _>>()
            .into()
    };
    let report = json!({
        "machine": machine,
        "versions": { "faultline": env!("CARGO_PKG_VERSION"), "k": k_version, "pinocchio": pin_version },
        "pinocchio_build": flags,
        "robot": { "urdf": "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
                   "base": faultline_peers::BASE, "tip": faultline_peers::TIP, "n": n },
        "timing": { "configurations": nq, "rounds": args.rounds, "samples_per_round": t.samples,
                    "sample_ns": t.sample_ns, "warmup_ns": t.warmup_ns,
                    "statistic": "median_ns = median of the rounds' medians, min_ns/max_ns over every sample",
                    "paired": "paired_k_over_faultline: k's ns / faultline's ns of alternating samples, median/min/max over every pair of every round" },
        "faultline": section("faultline."),
        "k": section("k."),
        "pinocchio": section("pinocchio."),
        "paired_k_over_faultline": paired.iter().map(|(k, r)| (k.to_string(), r.json())).collect::<serde_json::Map<_, _>>(),
        "checks": checks,
    });
    let text = serde_json::to_string_pretty(&report)?;
    println!("\n{text}");
    if let Some(path) = &args.json {
        std::fs::write(path, text + "\n")?;
    }
    Ok(())
}

/// faultline's FK at q: the hand pose (the case `faultline.fk`).
fn faultline_fk(frames: &mut Frames, chain: &Chain, q: &[f64]) {
    frames.update(chain, black_box(q)).unwrap();
    black_box(frames.tool_pose().translation.x);
}

/// faultline's FK and 6×n hand Jacobian at q (the case `faultline.fk_jacobian`).
fn faultline_fk_jacobian(frames: &mut Frames, chain: &Chain, q: &[f64], jac: &mut Matrix6xX<f64>) {
    frames.update(chain, black_box(q)).unwrap();
    let p = Point3::from(frames.tool_pose().translation.vector);
    frames.jacobian_into(chain.dof(), &p, jac).unwrap();
    black_box(jac[(0, 0)]);
}

/// k's FK at q: every link's pose (the case `k.fk`).
fn k_fk(arm: &k::SerialChain<f64>, q: &[f64]) {
    arm.set_joint_positions(black_box(q)).unwrap();
    let poses = arm.update_transforms();
    black_box(poses.last().map(|p| p.translation.x));
}

/// k's FK and hand Jacobian at q (the case `k.fk_jacobian`).
fn k_fk_jacobian(arm: &k::SerialChain<f64>, q: &[f64]) {
    arm.set_joint_positions(black_box(q)).unwrap();
    let j = k::jacobian(arm);
    black_box(j[(0, 0)]);
}

/// Runs the Pinocchio benchmark on the same configurations and timing, if it is built:
/// its JSON report and the flags it was compiled with.
fn run_pinocchio(args: &Args, urdf: &Path, qs: &[Vec<f64>]) -> Res<Option<(Value, String)>> {
    if !args.pinocchio.is_file() {
        eprintln!(
            "pinocchio: {} not found (benches/peers/run.sh builds it); its columns stay empty",
            args.pinocchio.display()
        );
        return Ok(None);
    }
    let configs = std::env::temp_dir().join(format!("faultline-peers-configs-{}.txt", std::process::id()));
    let text: String = qs
        .iter()
        .map(|q| q.iter().map(|v| format!("{v:.17e}")).collect::<Vec<_>>().join(" ") + "\n")
        .collect();
    std::fs::write(&configs, text)?;
    let t = &args.timing;
    let output = Command::new(&args.pinocchio)
        .arg(urdf)
        .arg(&configs)
        .arg(format!("{}", t.sample_ns))
        .arg(format!("{}", t.samples))
        .arg(format!("{}", t.warmup_ns))
        .output()?;
    let _ = std::fs::remove_file(&configs);
    if !output.status.success() {
        return Err(format!(
            "{} failed: {}",
            args.pinocchio.display(),
            String::from_utf8_lossy(&output.stderr)
        )
        .into());
    }
    let report: Value = serde_json::from_slice(&output.stdout)?;
    let flags_file = args.pinocchio.with_file_name("flags.txt");
    let flags = std::fs::read_to_string(flags_file)
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|_| "flags unknown".into());
    Ok(Some((report, flags)))
}

/// faultline's δ̂ against `reference/panda_crba_diag.json` (Pinocchio's Python API), if
/// present: the largest relative difference, path length and Euclidean φ.
fn reference_check(fl: &Faultline) -> Res<Option<Value>> {
    let path = repo().join("benches/peers/reference/panda_crba_diag.json");
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Ok(None);
    };
    let r: Value = serde_json::from_str(&text)?;
    let scale = 2.0 * (1.0 - 1f64.cos());
    let (mut path_length, mut euclid, mut count) = (0.0f64, 0.0f64, 0);
    for c in r["configurations"].as_array().cloned().unwrap_or_default() {
        let q = numbers(&c["q"]);
        let diag = numbers(&c["crba_diagonal"]);
        path_length = path_length.max(max_rel_diff(&fl.delta_hat(&q, &PathLength, 1.0)?, &diag));
        let scaled: Vec<f64> = diag.iter().map(|d| d * scale).collect();
        euclid = euclid.max(max_rel_diff(&fl.delta_hat(&q, &EuclideanDistance, 1.0)?, &scaled));
        count += 1;
    }
    Ok(Some(json!({
        "file": "benches/peers/reference/panda_crba_diag.json",
        "configurations": count,
        "path_length_unit_error_vs_crba_diagonal_max_rel": path_length,
        "euclidean_unit_error_vs_2_1_minus_cos1_times_crba_diagonal_max_rel": euclid,
    })))
}
