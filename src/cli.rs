//! The native CLI: `veer plan SCENARIO.json|-`, `veer svg SCENARIO.json|-` (a vector figure),
//! `veer png SCENARIO.json|-` (the same view as an image) and `veer dubins` (batch Dubins
//! lengths).

use std::io::{self, BufRead, BufWriter, Read, Write};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use veer::dubins;
use veer::geom::Pose;
use veer::plan;
use veer::scenario::Scenario;
use veer::svg::{self, SvgOptions};

#[derive(Parser)]
#[command(
    name = "veer",
    version,
    about = "Dubins path planning for fixed-wing UAVs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Plan a scenario (JSON, see docs/formats.md) and print the plan as JSON.
    Plan {
        /// The scenario file, or `-` for standard input.
        scenario: String,
    },
    /// Plan a scenario and print an SVG figure of it (the canvas's picture, exact arcs).
    Svg {
        /// The scenario file, or `-` for standard input.
        scenario: String,
        #[command(flatten)]
        figure: FigureArgs,
    },
    /// Plan a scenario and print a PNG image of it: the canvas's picture of `veer svg`'s view,
    /// drawn on a headless GPU (Mesa's lavapipe where there is none), without text labels.
    Png {
        /// The scenario file, or `-` for standard input.
        scenario: String,
        #[command(flatten)]
        figure: FigureArgs,
        /// Pixels per figure pixel: 1, 2 or 4.
        #[arg(long, default_value_t = 1, value_parser = parse_scale)]
        scale: u32,
    },
    /// Read lines `x0 y0 h0 x1 y1 h1 rho` (headings in degrees) from standard input and print
    /// `length word` for the shortest Dubins path of each.
    Dubins,
}

/// What a figure shows: `veer svg`'s and `veer png`'s options.
#[derive(clap::Args)]
struct FigureArgs {
    /// Leave out the direct (Dubins) paths.
    #[arg(long)]
    no_direct: bool,
    /// Leave out the left candidates.
    #[arg(long)]
    no_left: bool,
    /// Leave out the right candidates.
    #[arg(long)]
    no_right: bool,
    /// Show the construction: turn circles at start and goal, avoidance circles, segment joins.
    #[arg(long)]
    construction: bool,
    /// The world rectangle to show, `X0,Y0,X1,Y1` in metres (lower-left, upper-right; the
    /// page's current view); without it the figure fits the scene.
    #[arg(long, value_parser = parse_view, allow_hyphen_values = true)]
    view: Option<svg::ViewBox>,
    /// Figure width in pixels.
    #[arg(long, default_value_t = svg::DEFAULT_SIZE_PX[0], value_parser = clap::value_parser!(u32).range(1..=MAX_SIZE_PX))]
    width: u32,
    /// Figure height in pixels.
    #[arg(long, default_value_t = svg::DEFAULT_SIZE_PX[1], value_parser = clap::value_parser!(u32).range(1..=MAX_SIZE_PX))]
    height: u32,
}

impl FigureArgs {
    fn options(&self) -> SvgOptions {
        SvgOptions {
            shown: veer::scene::Shown {
                direct: !self.no_direct,
                left: !self.no_left,
                right: !self.no_right,
                construction: self.construction,
                ..veer::scene::Shown::default()
            },
            size_px: [self.width, self.height],
            view: self.view,
            ..SvgOptions::default()
        }
    }
}

/// The largest figure side `veer svg` accepts (px).
const MAX_SIZE_PX: i64 = svg::MAX_SIZE_PX as i64;

/// `--scale 1|2|4`.
fn parse_scale(text: &str) -> Result<u32, String> {
    text.parse::<u32>()
        .ok()
        .filter(|s| veer::render::raster::SCALES.contains(s))
        .ok_or_else(|| format!("the scale is 1, 2 or 4, not {text:?}"))
}

/// `--view X0,Y0,X1,Y1`.
fn parse_view(text: &str) -> Result<svg::ViewBox, String> {
    let numbers: Vec<f64> = text
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|e| format!("{v:?} is not a number ({e})"))
        })
        .collect::<Result<_, _>>()?;
    let [x0, y0, x1, y1] = numbers[..] else {
        return Err(format!(
            "expected X0,Y0,X1,Y1 (four numbers), got {} in {text:?}",
            numbers.len()
        ));
    };
    svg::view_box([x0, y0, x1, y1])
}

/// Runs the CLI: 0 on success, 1 on bad input (message on stderr), 2 on bad usage (clap).
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Plan { scenario } => run_plan(&scenario),
        Command::Svg { scenario, figure } => run_svg(&scenario, &figure.options()),
        Command::Png {
            scenario,
            figure,
            scale,
        } => run_png(&scenario, &figure.options(), scale),
        Command::Dubins => run_dubins(io::stdin().lock(), &mut io::stdout().lock()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("veer: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Reads the text at `source` (`-`: standard input); also returns the name its errors are
/// reported under.
fn read_text(source: &str) -> Result<(String, &str), String> {
    let text = if source == "-" {
        let mut s = String::new();
        io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| format!("reading standard input: {e}"))?;
        s
    } else {
        std::fs::read_to_string(source).map_err(|e| format!("reading {source}: {e}"))?
    };
    let name = if source == "-" { "<stdin>" } else { source };
    Ok((text, name))
}

/// Reads and parses the scenario at `source` (`-`: standard input); also returns the name its
/// errors are reported under.
fn read_scenario(source: &str) -> Result<(Scenario, &str), String> {
    let (text, name) = read_text(source)?;
    let scenario = Scenario::from_json(&text).map_err(|e| format!("{name}: {e}"))?;
    Ok((scenario, name))
}

fn run_plan(source: &str) -> Result<(), String> {
    let (text, name) = read_text(source)?;
    // The library's one path from text to plan JSON, which the Python package calls too.
    let plan = plan::plan_json(&text).map_err(|e| format!("{name}: {e}"))?;
    println!("{plan}");
    Ok(())
}

fn run_svg(source: &str, options: &SvgOptions) -> Result<(), String> {
    let (scenario, name) = read_scenario(source)?;
    let figure = svg::figure_for(&scenario, options).map_err(|e| format!("{name}: {e}"))?;
    let mut out = io::stdout().lock();
    out.write_all(figure.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| format!("writing the figure: {e}"))
}

fn run_png(source: &str, options: &SvgOptions, scale: u32) -> Result<(), String> {
    let (scenario, name) = read_scenario(source)?;
    let image = veer::render::raster::png_for(&scenario, options, scale)
        .map_err(|e| format!("{name}: {e}"))?;
    let mut out = io::stdout().lock();
    out.write_all(&image)
        .and_then(|()| out.flush())
        .map_err(|e| format!("writing the image: {e}"))
}

const FIELDS: [&str; 7] = ["x0", "y0", "h0", "x1", "y1", "h1", "rho"];

/// One `length word` line per input line; stops at the first bad line, naming it.
fn run_dubins(input: impl BufRead, out: &mut impl Write) -> Result<(), String> {
    let mut out = BufWriter::new(out);
    for (i, line) in input.lines().enumerate() {
        let n = i + 1;
        let line = line.map_err(|e| format!("line {n}: {e}"))?;
        let text = line.trim();
        if text.is_empty() || text.starts_with('#') {
            continue;
        }
        let words: Vec<&str> = text.split_whitespace().collect();
        if words.len() != FIELDS.len() {
            return Err(format!(
                "line {n}: expected 7 numbers `x0 y0 h0 x1 y1 h1 rho`, got {}",
                words.len()
            ));
        }
        let mut v = [0.0; 7];
        for (k, w) in words.iter().enumerate() {
            let x: f64 = w
                .parse()
                .map_err(|_| format!("line {n}: {} is not a number: {w:?}", FIELDS[k]))?;
            if !x.is_finite() {
                return Err(format!(
                    "line {n}: {} must be a finite number, got {w}",
                    FIELDS[k]
                ));
            }
            v[k] = x;
        }
        let path = dubins::shortest(
            Pose::from_degrees(v[0], v[1], v[2]),
            Pose::from_degrees(v[3], v[4], v[5]),
            v[6],
        )
        .map_err(|e| format!("line {n}: {e}"))?;
        writeln!(out, "{} {}", path.length(), path.word()).map_err(|e| e.to_string())?;
    }
    out.flush().map_err(|e| e.to_string())
}
