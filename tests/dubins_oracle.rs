#![cfg(not(target_arch = "wasm32"))]
//! veer against the `dubins_paths` crate (a port of AndrewWalker's Dubins-Curves) on 2·10⁵
//! queries: 10⁵ random ones, and 10⁵ re-planned from a point of a shortest path (its joins, its
//! end, or a random point), where rounding puts turns at 0 ≈ 2π and circles exactly touching.
//!
//! Wherever the two disagree, veer must be the one that is right (on re-planned queries the
//! true answer is known: the rest of the path, L − s) and the crate's answer must be one of its
//! two known faults:
//! - a spurious loop: its path for veer's word is longer by a whole number of turns, 2πρk
//!   (mod2π of a tiny negative angle; Dubins-Curves#15);
//! - a missing word: its discriminant for veer's word came out slightly negative where two
//!   circles touch or coincide, so it rejects the word (OMPL clamps these).

mod common;

use std::collections::BTreeMap;
use std::f64::consts::TAU;

use common::{random_query, scale, Rng};
use dubins_paths::f64::{DubinsPath as Their, Intermediate, PosRot};
use dubins_paths::PathType;
use veer::dubins::{Dubins, Word};
use veer::geom::Pose;

const N: usize = 100_000;

fn their_type(w: Word) -> PathType {
    match w {
        Word::Lsl => PathType::LSL,
        Word::Lsr => PathType::LSR,
        Word::Rsl => PathType::RSL,
        Word::Rsr => PathType::RSR,
        Word::Rlr => PathType::RLR,
        Word::Lrl => PathType::LRL,
    }
}

fn our_word(t: PathType) -> Word {
    Word::ALL
        .into_iter()
        .find(|&w| their_type(w) == t)
        .unwrap_or(Word::Lsl)
}

fn pos_rot(p: &Pose) -> PosRot {
    PosRot::from_floats(p.position.x, p.position.y, p.heading)
}

/// Whether `excess` is a whole, positive number of turns of radius `rho`, to within `tol`.
fn whole_loops(excess: f64, rho: f64, tol: f64) -> bool {
    let k = (excess / (TAU * rho)).round();
    k >= 1.0 && (excess - k * TAU * rho).abs() <= tol
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Verdict {
    /// Same length and word.
    Agree,
    /// Same length, another word giving a path of the same length (e.g. a zero-length first
    /// arc that may be read as L or R).
    Tie,
    /// The crate's path is longer by whole turns.
    CrateLoops,
    /// The crate's path for veer's word has a spurious loop, so it chose a longer word.
    CrateLoopsInWinner,
    /// The crate rejected veer's word (a discriminant rounded below 0) and chose a longer one.
    CrateMissesWord,
}

fn judge(start: Pose, goal: Pose, rho: f64) -> Result<Verdict, String> {
    let ours = Dubins::new(start, goal, rho).map_err(|e| e.to_string())?;
    let best = ours.shortest();
    let (q0, q1) = (pos_rot(&start), pos_rot(&goal));
    let theirs = Their::shortest_from(q0, q1, rho).map_err(|e| e.to_string())?;
    // The crate takes the square root of an expanded discriminant: where circles touch its
    // line length carries ~√ε·ρ ≈ 1e-8·ρ of rounding. Anything larger is a real difference.
    let tol = 1e-9 * scale(&start, &goal, rho) + 1e-7 * rho;
    let excess = theirs.length() - best.length();
    let their_word = our_word(theirs.path_type);
    if excess.abs() <= tol {
        if their_word == best.word() {
            return Ok(Verdict::Agree);
        }
        let same = ours
            .word(their_word)
            .is_some_and(|p| (p.length() - best.length()).abs() <= tol);
        return if same {
            Ok(Verdict::Tie)
        } else {
            Err(format!(
                "crate's {their_word} {:?} has our length ({} {:?}) but ours is {:?}",
                theirs.param,
                best.word(),
                best.params(),
                ours.word(their_word).map(|p| p.params())
            ))
        };
    }
    if excess < 0.0 {
        return Err(format!(
            "the crate is shorter: {their_word} {} < our {} {}",
            theirs.length(),
            best.word(),
            best.length()
        ));
    }
    if whole_loops(excess, rho, tol) {
        return Ok(Verdict::CrateLoops);
    }
    match Intermediate::new(q0, q1, rho).word(their_type(best.word())) {
        Err(_) => Ok(Verdict::CrateMissesWord),
        Ok(p) => {
            let their_len = (p[0] + p[1] + p[2]) * rho;
            if whole_loops(their_len - best.length(), rho, tol) {
                Ok(Verdict::CrateLoopsInWinner)
            } else {
                Err(format!(
                    "unexplained: ours {} {:?}, theirs {:?} {:?}, theirs for {}: {p:?}",
                    best.word(),
                    best.params(),
                    theirs.path_type,
                    theirs.param,
                    best.word()
                ))
            }
        }
    }
}

fn tally(counts: &BTreeMap<Verdict, usize>) -> String {
    format!("{counts:?}")
}

#[test]
fn random_queries_agree_with_the_crate() {
    let mut rng = Rng::new(0x5EED_0001);
    let mut counts = BTreeMap::new();
    for i in 0..N {
        let (start, goal, rho) = random_query(&mut rng);
        let v = judge(start, goal, rho)
            .unwrap_or_else(|e| panic!("query {i} {start:?} {goal:?} {rho}: {e}"));
        *counts.entry(v).or_insert(0usize) += 1;
    }
    println!("random queries: {}", tally(&counts));
    let agree = counts.get(&Verdict::Agree).copied().unwrap_or(0);
    // Generic queries are far from every degenerate case: no disagreement at all.
    assert!(
        agree + counts.get(&Verdict::Tie).copied().unwrap_or(0) == N,
        "{}",
        tally(&counts)
    );
}

#[test]
fn replanned_queries_disagree_only_where_the_crate_is_wrong() {
    let mut rng = Rng::new(0x5EED_0002);
    let mut counts = BTreeMap::new();
    for i in 0..N {
        let (start, goal, rho) = random_query(&mut rng);
        let path = Dubins::new(start, goal, rho).unwrap().shortest().to_path();
        let segs = path.segments();
        let length = path.length();
        let s = match i % 4 {
            0 => segs[0].length(),
            1 => segs[0].length() + segs[1].length(),
            2 => length,
            _ => rng.unit() * length,
        };
        let from = path.pose_at(s);
        // The truth is known: the rest of the path. veer must find it.
        let again = Dubins::new(from, goal, rho).unwrap().shortest();
        let tol = 1e-9 * scale(&start, &goal, rho);
        assert!(
            (again.length() - (length - s)).abs() <= tol,
            "query {i}: re-planned {} instead of {}",
            again.length(),
            length - s
        );
        let v = judge(from, goal, rho).unwrap_or_else(|e| panic!("query {i}: {e}"));
        *counts.entry(v).or_insert(0usize) += 1;
    }
    println!("re-planned queries: {}", tally(&counts));
    // The crate's known fault must show up here, or this test is not testing anything.
    assert!(
        counts.get(&Verdict::CrateLoops).copied().unwrap_or(0) > N / 100,
        "{}",
        tally(&counts)
    );
}

// Each word on its own, not only the winner (ompl#123 and Dubins-Curves#2 were bugs in one
// CCC word that the shortest hid): same existence, same segment lengths.
#[test]
fn every_word_agrees_with_the_crate_on_random_queries() {
    let mut rng = Rng::new(0x5EED_0003);
    let mut compared = 0;
    for i in 0..N {
        let (start, goal, rho) = random_query(&mut rng);
        let ours = Dubins::new(start, goal, rho).unwrap();
        let theirs = Intermediate::new(pos_rot(&start), pos_rot(&goal), rho);
        for w in Word::ALL {
            match (ours.word(w), theirs.word(their_type(w))) {
                (None, Err(_)) => {}
                (Some(p), Ok(q)) => {
                    for (a, b) in p.params().iter().zip(q) {
                        assert!(
                            (a - b).abs() <= 1e-9 * scale(&start, &goal, rho) / rho,
                            "query {i} {w}: {:?} vs {q:?}",
                            p.params()
                        );
                    }
                    compared += 1;
                }
                (a, b) => panic!(
                    "query {i} {w}: ours {:?}, theirs {b:?}",
                    a.map(|p| p.params())
                ),
            }
        }
    }
    // Most queries have CCC words too (goals within 10ρ), so all six were exercised.
    assert!(compared > 3 * N, "{compared}");
}
