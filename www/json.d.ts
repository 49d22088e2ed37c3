// The JSON the wasm hands the page as strings, as the page's scripts read it (checked with
// `tsc --checkJs`, see tsconfig.json). Each shape names the Rust that writes it; the scenario
// and plan JSON are docs/formats.md's.

/** A point or vector, world metres (or CSS pixels where said). */
export type Point = [number, number];

/** The layers the page shows or hides (`App.setLayer`). */
export interface Layers {
  direct: boolean;
  left: boolean;
  right: boolean;
  construction: boolean;
  chosen: boolean;
}

/** A path's curvature profile (crates/picture/src/summary.rs, `Profile`). */
export interface Profile {
  /** Degrees anticlockwise from +x. */
  start_heading: number;
  pieces: { length: number; curvature: number }[];
}

/** One row of the panel's path table (crates/app/src/report.rs, `PathRow`). */
export interface PathRow {
  name: string;
  word: string;
  length: number;
  /** null where infinite (no obstacle). */
  min_clearance: number | null;
  chosen: boolean;
  /** The shortest path's side ('left' or 'right'), where the page adds its row. */
  side?: string;
}

/** One vehicle's result in the panel (report.rs, `VehicleReport`). */
export interface VehicleReport {
  id: string;
  /** 'direct', 'left', 'right', or null for no path. */
  chosen: string | null;
  reason: string;
  profiles: { direct: Profile; left?: Profile; right?: Profile } | null;
  paths: PathRow[];
  /** Where the first path fails, CSS pixels from the canvas's corner. */
  fault: Fault | null;
}

export interface Fault {
  message: string;
  css: Point;
}

/** The selected object's editable values (report.rs, `Selected`). */
export interface Selected {
  kind: 'obstacle' | 'start' | 'goal' | 'waypoint';
  /** The obstacle's index, or the vehicle's (a pose's, a waypoint's). */
  index: number;
  id: string;
  x: number;
  y: number;
  /** A waypoint's place in its vehicle's route. */
  waypoint?: number;
  /** A waypoint's: the one given, else the one its route passes it at (absent until planned). */
  heading?: number;
  /** A waypoint's heading is chosen by veer (not given). */
  heading_free?: boolean;
  radius?: number;
  margin?: number;
  velocity?: Point;
  turn_radius?: number;
  speed?: number | null;
}

/** `App.panel()` (report.rs, `Panel`). */
export interface Panel {
  revision: number;
  backend: string;
  plan_ms: number;
  can_undo: boolean;
  can_redo: boolean;
  obstacles: number;
  default_margin: number;
  layers: Layers;
  vehicle: { id: string; turn_radius: number; speed: number | null } | null;
  selected: Selected | null;
  marker_s: number | null;
  hover: { kind: string; index: number } | null;
  vehicles: (VehicleReport | null)[];
  timeline: {
    time: number;
    duration: number | null;
    planned_revision: number | null;
    uavs: (Point | null)[];
  } | null;
  /** Present for a scene the extras plan whole (in time, or a route): the revision of the
   * plan shown, null until the first lands. */
  whole: { planned_revision: number | null } | null;
  description: string;
  /** The scenario asks its vehicles to arrive together (`arrive_together`). */
  arrive_together: boolean;
  /** The time asked for (`arrival_time`), or null: as early as all can. */
  arrival_time: number | null;
}

/** `App.colors()` (report.rs, `Colors`): CSS colours. */
export interface AppColors {
  left: string;
  right: string;
  direct: string;
  chosen_direct: string;
  highlight: string;
  uav: string;
  velocity: string;
}

/** The extras' `themeColors()` (crates/extras/src/lib.rs): CSS colours. */
export interface ThemeColors {
  start: string;
  goal: string;
  obstacle: string;
  safety: string;
  left: string;
  right: string;
  direct: string;
  chosen_direct: string;
  uav: string;
  velocity: string;
  approach: string;
  highlight: string;
  fleet: string[];
}

/** One of the extras' `presets()`. */
export interface PresetInfo {
  id: string;
  title: string;
  description: string;
}

/** A pose of the scenario JSON (docs/formats.md). */
export interface ScenarioPose {
  x: number;
  y: number;
  /** Degrees. */
  heading: number;
}

/** The scenario JSON as `App.scenarioJson()` writes it (docs/formats.md): the fields the page
 * reads. */
export interface Scenario {
  /** The vehicles must arrive together (absent: false). */
  arrive_together?: boolean;
  obstacles: {
    id: string;
    x: number;
    y: number;
    radius: number;
    margin: number;
    velocity?: { x: number; y: number } | null;
  }[];
  vehicles: {
    id: string;
    start: ScenarioPose;
    goal: ScenarioPose;
    turn_radius: number;
    speed?: number | null;
  }[];
}

/** The plan JSON as `veer plan` prints it (docs/formats.md): the fields the page reads. */
export interface Plan {
  min_separation?: number;
  /** Where the vehicles arrive together: the common time T (s), the time asked for, and the
   * vehicle whose earliest arrival sets T. */
  arrival?: { time: number; requested: number | null; latest: string | null };
  vehicles: {
    id: string;
    error?: string;
    closest_approaches?: Approach[];
    residual_conflicts?: Approach[];
  }[];
}

/** An APPROACH of the plan JSON (docs/formats.md). */
export interface Approach {
  with: string;
  kind: 'obstacle' | 'vehicle';
  time: number;
  distance: number;
  clearance: number;
}

/** Where a static scene's shortest path is shorter than the first answer (the extras'
 * `Planned.shorter`, one per vehicle or null). */
export interface Shorter {
  side: string;
  word: string;
  length: number;
  min_clearance: number | null;
  profile: Profile;
  first_length: number;
  touches: string[];
  free_turns: number;
  sentence: string;
}

/** One step of Explain (crates/picture/src/explain.rs, `Step`). */
export interface ExplainStep {
  title: string;
  caption: string;
  formula: string;
  layers: Layers;
  /** How many segments of the left and right candidates are drawn (negative: all). */
  reveal: [number, number];
  /** The obstacle ringed, or -1. */
  emphasis: number;
  /** The time to show (s), or null. */
  time: number | null;
  /** The view of the step's geometry `[x0, y0, x1, y1]`, or null. */
  focus: [number, number, number, number] | null;
  words: { word: string; length: number | null; shortest: boolean; points: Point[] }[];
  marks: { x: number; y: number; label: string }[];
  /** `[cx, cy, r]`, world metres. */
  circles: [number, number, number][];
}
