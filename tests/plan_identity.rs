//! The plan JSON of every fixture and example scene is byte for byte what `veer plan` printed
//! before the workspace split (issue 15): `tests/fixtures/plan_digests.tsv` holds the FNV-1a
//! digest of each plan (or, for a refused scene, of its message) as the CLI of commit 3869287,
//! the last before the move, printed it. A change that moves a plan on purpose says why in its
//! commit and writes the new digests (`VEER_UPDATE_DIGESTS=1 cargo test --test plan_identity`).

use veer::plan::plan_json;
use veer::presets;

const DIGESTS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/plan_digests.tsv"
);

/// FNV-1a, 64 bit (Fowler, Noll & Vo): a digest to compare by, not for security.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Every scene, named as the digests name it, with its scenario JSON: the fixtures (the CLI's
/// input files), each preset at seeds 1 and 2, and busy skies in time at four sizes.
fn scenes() -> Vec<(String, String)> {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut files: Vec<String> = std::fs::read_dir(format!("{root}/tests/fixtures"))
        .unwrap()
        .map(|d| d.unwrap().path())
        .filter(|p| p.is_dir())
        .flat_map(|dir| std::fs::read_dir(dir).unwrap().map(|f| f.unwrap().path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .map(|p| p.strip_prefix(root).unwrap().to_string_lossy().into_owned())
        .collect();
    files.sort();
    files.push("tests/fixtures/scenario.json".into());
    let mut out: Vec<(String, String)> = files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(format!("{root}/{f}")).unwrap();
            (f, text)
        })
        .collect();
    // Each group in the order of its names.
    let mut examples: Vec<(String, String)> = Vec::new();
    for p in presets::PRESETS {
        for seed in [1, 2] {
            let s = presets::preset(p.id, seed).unwrap();
            examples.push((format!("preset {} {seed}", p.id), s.to_json()));
        }
    }
    examples.sort();
    out.extend(examples);
    let mut traffic: Vec<(String, String)> = Vec::new();
    for seed in 1..=8 {
        for (movers, uavs) in [(10, 4), (100, 10), (30, 6), (3, 3)] {
            let s = presets::busy_traffic(seed, movers, uavs);
            traffic.push((format!("busy_traffic {seed} {movers} {uavs}"), s.to_json()));
        }
    }
    traffic.sort();
    out.extend(traffic);
    out
}

/// The digest line of a scene: its plan JSON's, or its refusal's.
fn digest(name: &str, scenario: &str) -> String {
    match plan_json(scenario) {
        Ok(json) => format!("{name}\tplan\t{:016x}", fnv1a(json.as_bytes())),
        Err(e) => format!("{name}\terror\t{:016x}", fnv1a(e.to_string().as_bytes())),
    }
}

#[test]
fn every_fixture_and_preset_plans_as_before_the_split() {
    let now: Vec<String> = scenes().iter().map(|(n, s)| digest(n, s)).collect();
    let recorded = std::fs::read_to_string(DIGESTS).unwrap();
    let (header, before): (Vec<&str>, Vec<&str>) =
        recorded.lines().partition(|l| l.starts_with('#'));
    if std::env::var_os("VEER_UPDATE_DIGESTS").is_some() {
        let text = header.iter().map(|l| format!("{l}\n")).collect::<String>() + &now.join("\n");
        std::fs::write(DIGESTS, text + "\n").unwrap();
        return;
    }
    let names = |lines: &[&str]| -> Vec<String> {
        lines
            .iter()
            .map(|l| l.split('\t').next().unwrap().to_owned())
            .collect()
    };
    let now_refs: Vec<&str> = now.iter().map(String::as_str).collect();
    assert_eq!(
        names(&now_refs),
        names(&before),
        "the scenes are the ones recorded"
    );
    let moved: Vec<&str> = now_refs
        .iter()
        .zip(&before)
        .filter(|(a, b)| a != b)
        .map(|(a, _)| a.split('\t').next().unwrap())
        .collect();
    assert!(moved.is_empty(), "plans that changed: {moved:?}");
    assert!(before.len() >= 80, "{} scenes", before.len());
    assert!(
        before.iter().any(|l| l.contains("\terror\t")),
        "a refusal among them"
    );
}
