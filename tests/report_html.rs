//! `clutterbench report` end to end: a tiny run, its report, and the page loaded in headless
//! Chromium, which must show the success table and decode every image. Chromium is installed
//! with apt-get when it is missing; the test is skipped (saying so) only where that fails.
mod common;
use std::path::Path;
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_clutterbench"))
}

use common::temp_dir;

fn ok(out: Output) -> String {
    assert!(out.status.success(), "command failed:\n{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn runs(cmd: &str) -> bool {
    Command::new(cmd).arg("--version").output().is_ok_and(|o| o.status.success())
}

/// The Chromium command, installing Debian's package when none is on PATH.
fn chromium() -> Option<&'static str> {
    let find = || ["chromium", "chromium-browser"].into_iter().find(|c| runs(c));
    if let Some(c) = find() {
        return Some(c);
    }
    eprintln!("no chromium on PATH: installing it with apt-get");
    let apt = |args: &[&str]| Command::new("apt-get").args(args).env("DEBIAN_FRONTEND", "noninteractive").status().is_ok_and(|s| s.success());
    if !(apt(&["update"]) && apt(&["install", "-y", "chromium"])) {
        eprintln!("apt-get could not install chromium");
    }
    find()
}

/// Headless Chromium on `page` with `args` (its own profile folder, so runs do not collide).
fn headless(chromium: &str, profile: &Path, args: &[String], page: &Path) -> Output {
    Command::new(chromium)
        .args(["--headless", "--disable-gpu", "--no-sandbox", "--no-first-run", "--virtual-time-budget=10000"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap()
}

#[test]
fn the_report_renders_its_table_and_images_in_headless_chromium() {
    let root = temp_dir("tiny");
    let run = root.join("runs/random/block-normal");
    ok(bin()
        .args(["run", "--planner", "random", "--scenario", "block-normal", "--trials", "2", "--seed", "1", "--candidates", "20", "--width", "160", "--height", "120", "--out"])
        .arg(&run)
        .output()
        .unwrap());
    let report = root.join("report");
    let said = ok(bin().args(["report", "--runs"]).arg(root.join("runs")).args(["--image-width", "160", "--out"]).arg(&report).output().unwrap());
    assert!(said.contains("2 trial pictures"), "{said}");
    for f in ["index.html", "plots/success.svg", "plots/success.png", "scenes/strip.png", "cells/random/block-normal/trial_0000.png", "cells/random/block-normal/trial_0001.png"] {
        assert!(report.join(f).is_file(), "{f} missing");
    }
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    let images = html.matches("<img ").count();
    assert_eq!(images, 4, "the chart, the strip and two trials");
    let summary = std::fs::read_to_string(run.join("summary.csv")).unwrap();
    let pct: f64 = summary.lines().nth(1).unwrap().split(',').nth(4).unwrap().parse().unwrap();

    let Some(chromium) = chromium() else {
        eprintln!("SKIPPED: headless Chromium is not available and could not be installed");
        return;
    };
    let page = std::fs::canonicalize(report.join("index.html")).unwrap();
    let profile = root.join("chromium-profile");
    let out = headless(chromium, &profile, &["--dump-dom".into()], &page);
    let dom = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success() && dom.contains("</html>"), "chromium --dump-dom failed:\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(
        dom.contains(&format!("data-images-ok=\"{images}\"")) && dom.contains(&format!("data-images-total=\"{images}\"")),
        "not every image decoded:\n{}",
        dom.lines().find(|l| l.contains("<body")).unwrap_or("")
    );
    assert!(dom.contains("<table class=\"success\" id=\"success\">") && dom.contains("<th>random</th>") && dom.contains(&format!("{pct:.1} [")), "the success table is missing from the DOM");
    assert!(dom.contains("id=\"cell-random-block-normal\"") && dom.contains("trial 0") && dom.contains("trial 1"), "the gallery is missing");

    let shot = root.join("screenshot.png");
    let out = headless(chromium, &profile, &[format!("--screenshot={}", shot.display()), "--window-size=1280,1600".into()], &page);
    assert!(out.status.success() && shot.is_file(), "chromium --screenshot failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let decoder = png::Decoder::new(std::fs::File::open(&shot).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (1280, 1600));
    let colours: std::collections::HashSet<&[u8]> = buf[..info.buffer_size()].chunks(info.color_type.samples()).collect();
    assert!(colours.len() > 200, "the screenshot is nearly blank ({} colours)", colours.len());
    let _ = std::fs::remove_dir_all(&root);
}
