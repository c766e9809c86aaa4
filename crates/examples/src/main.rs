//! `faultline`: how far each part of a manipulator moves if one joint fails.
#![forbid(unsafe_code)]

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cli;

/// How far each part of a manipulator moves if one joint fails, and how to keep it small.
#[derive(Debug, Parser)]
#[command(name = "faultline", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Forward kinematics: joint axes, link poses and the tool Jacobian at q (base frame).
    Frames(cli::frames::FramesArgs),
    /// Inverse kinematics: a configuration within the limits that puts the tool at a pose.
    Ik(cli::ik::IkArgs),
    /// Failure measures δ̂_i (or o_i of one link's object) and their gradients at q.
    Measure(cli::measure::MeasureArgs),
    /// Interest parameters m, h, I of every link's object, each in its own link frame.
    Moments(cli::moments::MomentsArgs),
    /// Where a free-swinging joint comes to rest under gravity at q.
    Settle(cli::settle::SettleArgs),
    /// The best (or worst) configuration for a failure cost that self-motion reaches, task held.
    Optimize(cli::optimize::OptimizeArgs),
    /// The self-motion loop(s) of a task value, inside the limits, and a failure cost's extrema on them.
    SelfMotion(cli::self_motion::SelfMotionArgs),
    /// The paper's four examples reproduced: figures (SVG), a table, and the numbers as JSON.
    Paper(cli::paper::PaperArgs),
    /// A workspace map: at each hand position of a grid, reachable or not and a failure cost's best and worst over the self-motion.
    Map(cli::map::MapArgs),
    /// Join the shard files of `faultline map --shard K/N` into one map.
    MapMerge(cli::map::MapMergeArgs),
    /// Draw a map's best (or worst) cost over one z-slice of its grid as an SVG heat map.
    MapPlot(cli::map::MapPlotArgs),
    /// Follow a hand path from a CSV while the self-motion minimises or holds a failure cost.
    Track(cli::track::TrackArgs),
    /// Write a self-contained 3-D page (HTML, no network) of the robot, each joint's failure and the self-motion.
    View(cli::view::ViewArgs),
    /// Per joint, the clearance of its failure motion against a scene of obstacles: start, smallest, first contact.
    Clearance(cli::clearance::ClearanceArgs),
    /// Issue 31's study: how often the Σδ̂ minimiser of a self-motion loop is collision-free, and the clearance it gives up.
    ClearanceStudy(cli::clearance_study::StudyArgs),
    /// Time faultline's own hot paths in-process (FK, δ̂, ∇δ̂, a control tick, a GP step): medians, min, max.
    Bench(cli::bench::BenchArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version: print them as clap does
        Err(e) => {
            // A usage error, as one line like every other error: clap's message and its
            // list of possible values, without the usage block and the help hint.
            let text = e.render().to_string();
            let kept: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .filter(|l| !l.is_empty())
                .collect();
            let joined = kept.join(" ");
            eprintln!("error: {}", one_line(joined.strip_prefix("error: ").unwrap_or(&joined)));
            return ExitCode::from(2);
        }
    };
    let result = match &cli.command {
        Command::Frames(a) => cli::frames::run(a),
        Command::Ik(a) => cli::ik::run(a),
        Command::Measure(a) => cli::measure::run(a),
        Command::Moments(a) => cli::moments::run(a),
        Command::Settle(a) => cli::settle::run(a),
        Command::Optimize(a) => cli::optimize::run(a),
        Command::SelfMotion(a) => cli::self_motion::run(a),
        Command::Map(a) => cli::map::run(a),
        Command::MapMerge(a) => cli::map::run_merge(a),
        Command::MapPlot(a) => cli::map::run_plot(a),
        Command::Track(a) => cli::track::run(a),
        Command::Paper(a) => cli::paper::run(a),
        Command::Bench(a) => cli::bench::run(a),
        Command::View(a) => cli::view::run(a),
        Command::Clearance(a) => cli::clearance::run(a),
        Command::ClearanceStudy(a) => cli::clearance_study::run(a),
    };
    match result {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {}", one_line(&e.to_string()));
            ExitCode::FAILURE
        }
    }
}

fn one_line(s: &str) -> String {
    let joined = s.split_whitespace().collect::<Vec<_>>().join(" ");
    cap(&joined, MAX_ERROR_CHARS)
}

/// The longest error line printed, in characters (docs/cli.md): a 100 KB name or value is
/// shown by its start and end.
const MAX_ERROR_CHARS: usize = 1000;

/// `s` itself when it has at most `max` characters, else its first ~¾ and last ~¼ around
/// `… [N characters left out] …`, at most `max` characters in all.
fn cap(s: &str, max: usize) -> String {
    let count = s.chars().count();
    if count <= max {
        return s.to_string();
    }
    let marker_room = 40;
    let head = (max - marker_room) * 3 / 4;
    let tail = max - marker_room - head;
    let left_out = count - head - tail;
    let start: String = s.chars().take(head).collect();
    let end: String = s.chars().skip(count - tail).collect();
    format!("{start} … [{left_out} characters left out] … {end}")
}

#[cfg(test)]
mod tests {
    use super::{cap, MAX_ERROR_CHARS};

    #[test]
    fn long_error_lines_keep_start_and_end_within_the_cap() {
        let s: String = "ab".repeat(50_000) + "the end";
        let c = cap(&s, MAX_ERROR_CHARS);
        assert!(c.chars().count() <= MAX_ERROR_CHARS, "{}", c.chars().count());
        assert!(c.starts_with("abab") && c.ends_with("the end"));
        let (start, rest) = c.split_once(" … [").unwrap();
        let (left, end) = rest.split_once(" characters left out] … ").unwrap();
        let left: usize = left.parse().unwrap();
        assert_eq!(start.chars().count() + left + end.chars().count(), s.chars().count());
        assert_eq!(cap("short", MAX_ERROR_CHARS), "short");
    }
}
