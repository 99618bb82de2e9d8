// The page: controls ⇄ state ⇄ URL, one SwingRun per change (in the wasm module), readouts, charts,
// the stick figure and the CSV download. No physics here: the numbers all come from swing-core.

import init, { SwingRun, defaults, parameters, choices, timeSeriesColumns } from './pkg/swing_wasm.js';
import { chartState, lineChart, stickFigure, stickPoints, STICK_COLUMNS } from './plot.js';
import { player } from './player.js';
import { initForward, updateForward } from './forward.js';
import { feedFlight, isBallLinkKey, readBallLink, setBallLinks, ballLinkValues, onBallLinkChange } from './flight.js';
import { initCapture } from './capture.js';
import { humanMessage, nameOf, quoted, readNumber, setSymbolText, shortNumber } from './words.js';
import { clearInvalid, errorOutput, labelName, markInvalid, numberBox } from './fields.js';
import { addDataLink, saveCsv } from './chartdata.js';
import { showFigure, columnShown, axisLabel, onUnitsChange, unitsFromUrl, UNITS_URL_KEY } from './units.js';

/** Settings keys with a slider and a number box: swing-core's inputs that have a page control. */
let SLIDERS = [];
/** Settings keys chosen from a list: swing-core's choices, and the page's gravity switch. */
let CHOICES = [];
/** Sent to the model only while the gravity menu says "on" (absent g: no gravity, as the thesis). */
const GRAVITY_KEYS = ['g', 'plane_angle'];
/** The page's gravity switch starts off, as the thesis; g and φ start at what switching it on gives. */
const GRAVITY_DEFAULTS = { gravity: 'off' };
/** Inputs unset by default start their controls at the value in effect (e.g. the preset's head mass). */
let CONTROL_DEFAULTS = {};
let KEYS = [];
/** The κ conventions' option labels by value ("κ = 2, thesis eq. 2.38 (its figures)"), from choices(). */
const CONVENTION_LABELS = new Map();
/** Each setting's name in sentences, by key: its control's label without the symbol (web/words.js). */
const NAMES = new Map();
/** Each number setting's unit as shown after a value ('°', 's', …; '' for none), by key. */
const UNITS = new Map();
/** Milliseconds of no typing after which a number box's text is taken (Enter or leaving it: at once). */
const TYPING_PAUSE_MS = 300;
/** The page's grid: 1,001 samples, one every 0.3 ms of the thesis' 0.3 s downswing. */
const PAGE_SAMPLES = 1001;
const COLOR = { psi: '#1f77b4', alpha: '#d62728', beta: '#2ca02c', gamma: '#9467bd' };
const DEGREES_PER_RADIAN = 180 / Math.PI;

const $ = (id) => document.getElementById(id);

/**
 * What tests and curious people can read: per-update timings (ms), the page's condition, the times
 * from navigation to the first frame painted with the charts in view (`interactiveMs`) and to every
 * panel built and drawn (`completeMs`, when `ready` turns true), and whether a throttled write of the
 * settings into the URL is still to come (`urlPending`); `chartsInFirstFrame`: the charts that frame drew.
 */
const page = {
  ready: false, updates: 0, timings: [], lastError: null, urlPending: false, interactiveMs: null, completeMs: null,
};
window.swingPage = page;

let pageDefaults;
/** The last valid settings: the swing shown, and what the URL holds. */
let state;
/**
 * The settings as the controls hold them: `state` with the edits since (which may be refused). A box
 * whose text is no number keeps its last number here and its complaint in `unreadable`.
 */
let typed;
/** Number boxes whose text is no number: key → the sentence saying so. */
const unreadable = new Map();
/** The last valid swing: its run (for the CSV), columns, summary figures and convention. */
let shown = null;
let scheduled = false;
/** The prescribed swing's stick-figure player (web/player.js). */
let stickPlayer;

/** A value of setting `key` as a sentence prints it: "90°", "0.1 s", "350 cc driver (Table 3.1)". */
function valueText(key, value) {
  if (CHOICES.includes(key)) return `“${[...$(key).options].find((o) => o.value === value)?.textContent ?? value}”`;
  const unit = UNITS.get(key) ?? '';
  return `${shortNumber(value)}${unit === '' || unit === '°' ? unit : ` ${unit}`}`;
}

/** Why the core refuses `values` (an error naming its key in `param`), or null for a possible swing. */
function refusal(values) {
  try {
    new SwingRun(settingsFor(values)).free();
    return null;
  } catch (err) {
    return err;
  }
}

/**
 * Why the core would refuse g or φ once gravity is switched on (null if it would not): with gravity
 * off they reach no model, yet a link must not carry an impossible one.
 */
function gravityRefusal(values) {
  if (values.gravity === 'on' || GRAVITY_KEYS.every((key) => Object.is(values[key], pageDefaults[key]))) return null;
  const err = refusal({ ...values, gravity: 'on' });
  return err && GRAVITY_KEYS.includes(err.param) ? err : null;
}

/** The core's refusal `err` in people's words, naming the control by its label. */
function describe(err) {
  const message = err instanceof Error ? err.message : String(err?.message ?? err);
  return humanMessage(message, err?.param ?? null, NAMES);
}

/**
 * The settings a shared link asks for, each bad one replaced by its default: `{ values, ball,
 * problems }` (`ball`: the ball panel's settings, web/flight.js reading its own keys), one sentence per
 * key the page could not use (not a number, not a choice, refused by the model's rules, or not a
 * setting at all).
 */
function readUrl() {
  const query = new URLSearchParams(window.location.search);
  const values = { ...pageDefaults };
  const ball = {};
  const problems = [];
  const fallback = (key) => `; the page uses ${valueText(key, pageDefaults[key])} instead.`;
  for (const [key, raw] of query) {
    // The units switch reads and writes its own key (web/units.js); its complaint joins the notice.
    if (key === UNITS_URL_KEY) {
      const { problem } = unitsFromUrl();
      if (problem) problems.push(`${problem}.`);
      continue;
    }
    if (isBallLinkKey(key)) {
      const read = readBallLink(key, raw);
      if (read.problem) problems.push(read.problem);
      else ball[key] = read.value;
      continue;
    }
    if (!KEYS.includes(key)) {
      problems.push(`${quoted(key)} is not a setting of this page; it was left out.`);
    } else if (CHOICES.includes(key)) {
      const options = [...$(key).options];
      if (options.some((o) => o.value === raw)) {
        values[key] = raw;
      } else {
        const allowed = options.map((o) => `“${o.textContent}”`).join(', ');
        problems.push(`${NAMES.get(key)}: ${quoted(raw)} is not one of its choices (${allowed})${fallback(key)}`);
      }
    } else {
      const read = readNumber(raw, NAMES.get(key));
      if (read.problem) problems.push(`${read.problem}${fallback(key)}`);
      else values[key] = read.value;
    }
  }
  // Numbers each fine alone may break the model's rules: the key the core blames goes back to its
  // default, until the swing is possible (every key once at most).
  for (let tries = 0; tries <= KEYS.length; tries++) {
    const err = refusal(values) ?? gravityRefusal(values);
    if (!err) break;
    const key = err.param;
    if (KEYS.includes(key) && !Object.is(values[key], pageDefaults[key])) {
      problems.push(`${describe(err)}${fallback(key)}`);
      values[key] = pageDefaults[key];
    } else {
      problems.push(`${describe(err)}; the page uses the defaults instead.`);
      Object.assign(values, pageDefaults);
      break;
    }
  }
  return { values, ball, problems };
}

/** The one notice listing what a shared link asked for that the page could not use (hidden if nothing). */
function showUrlProblems(problems) {
  const notice = $('url-notice');
  notice.hidden = problems.length === 0;
  $('url-problems').replaceChildren(...problems.map((text) => Object.assign(document.createElement('li'), { textContent: text })));
}

/**
 * Fewest milliseconds between two writes of the URL. Chromium's history.replaceState costs milliseconds
 * (and is rate-limited), more than the rest of a slider step: a drag writes it at the first step and
 * then at most this often, the last state always included.
 */
const URL_INTERVAL_MS = 250;
let urlWritten = -Infinity;
let urlTimer = 0;

function writeUrl() {
  if (urlTimer) return; // the pending write reads the state when it runs
  const wait = urlWritten + URL_INTERVAL_MS - performance.now();
  if (wait <= 0) {
    writeUrlNow();
  } else {
    page.urlPending = true;
    urlTimer = setTimeout(() => {
      urlTimer = 0;
      writeUrlNow();
      page.urlPending = false;
    }, wait);
  }
}

/** Only values that differ from the page's defaults go into the URL, so shared links stay short. */
function writeUrlNow() {
  urlWritten = performance.now();
  const query = new URLSearchParams();
  const current = new URLSearchParams(window.location.search);
  // The units switch's key is web/units.js' to write: kept as it is when valid.
  if (current.has(UNITS_URL_KEY) && !unitsFromUrl().problem) query.set(UNITS_URL_KEY, current.get(UNITS_URL_KEY));
  for (const key of KEYS) {
    if (!Object.is(state[key], pageDefaults[key])) query.set(key, String(state[key]));
  }
  for (const [key, value] of Object.entries(ballLinkValues())) query.set(key, value);
  const search = query.toString();
  const url = `${window.location.pathname}${search ? `?${search}` : ''}${window.location.hash}`;
  window.history.replaceState(null, '', url);
}

/**
 * The settings object for the wasm module. Values equal to the thesis' are left out, so the core uses
 * its exact presets — what `swing run` does without the matching flag. The page's grid is always sent.
 */
function settingsFor(values) {
  const settings = { samples: values.samples };
  for (const key of [...SLIDERS, ...CHOICES]) {
    if (key === 'gravity') continue;
    if (GRAVITY_KEYS.includes(key)) {
      if (values.gravity === 'on') settings[key] = values[key];
    } else if (!Object.is(values[key], pageDefaults[key])) {
      settings[key] = values[key];
    }
  }
  return settings;
}

/** The controls show `typed` (after a load or a reset: the settings in effect). */
function showControls() {
  for (const key of SLIDERS) {
    $(key).value = String(typed[key]);
    $(`${key}-range`).value = String(typed[key]);
  }
  for (const key of CHOICES) $(key).value = typed[key];
  $('samples').value = String(typed.samples);
  showGravity();
}

/** g and φ can be edited only while the gravity menu says "on". */
function showGravity() {
  for (const key of GRAVITY_KEYS) {
    $(key).disabled = typed.gravity !== 'on';
    $(`${key}-range`).disabled = typed.gravity !== 'on';
  }
}

function schedule() {
  if (scheduled) return;
  scheduled = true;
  // One recompute per frame however fast the slider moves: a drag never queues work behind it.
  requestAnimationFrame(() => {
    scheduled = false;
    update();
  });
}

function clearErrors() {
  // Nothing to clear after a valid swing: touching the DOM would cost a layout per slider step.
  if (!page.lastError) return;
  clearInvalid($('controls'));
  $('general-error').textContent = '';
  page.lastError = null;
}

/**
 * What the page still shows for each setting whose control holds something else (a refused or
 * unreadable value): "release time 0.1 s, shoulder finish angle 90°".
 */
function stillShown() {
  return KEYS.filter((key) => unreadable.has(key) || !Object.is(typed[key], state[key]))
    .map((key) => `${NAMES.get(key).toLowerCase()} ${valueText(key, state[key])}`)
    .join(', ');
}

/**
 * Shows what is wrong — the core's refusal `err` (or null) and each unreadable box — beside the control
 * concerned, and says in the status which values the swing shown keeps.
 */
function showError(err) {
  clearErrors();
  const problems = [...unreadable].map(([key, message]) => ({ key, message }));
  if (err) problems.push({ key: err.param ?? null, message: describe(err) });
  page.lastError = problems.map(({ key, message }) => ({ param: key, message }));
  const kept = shown ? stillShown() : '';
  for (const { key, message } of problems) {
    const text = kept ? `${message.replace(/[^.]$/, '$&.')} The swing shown keeps the last valid values: ${kept}.` : message;
    if (!(key && markInvalid($(key), text))) $('general-error').textContent = text;
  }
  $('status').textContent = shown
    ? `Not a possible swing: the plots and readouts still show the last valid one (${kept}).`
    : 'Not a possible swing.';
}

function extract(run) {
  const columns = {};
  const names = ['t_s', ...CHARTS.flatMap((chart) => chart.series.map((s) => s.column)), ...STICK_COLUMNS];
  for (const name of new Set(names)) columns[name] = run.column(name);
  const figures = new Map(run.summary().map((f) => [f.name, f]));
  return {
    columns,
    series: chartSeries(columns),
    figures,
    stick: stickPoints(columns),
    samples: run.samples,
    duration: run.duration,
    convention: CONVENTION_LABELS.get(run.convention) ?? `κ = ${run.kappa}`,
    conditions: run.conditions,
  };
}

/**
 * Recomputes the swing the controls describe. A possible one becomes the last valid swing (drawn, and
 * written into the URL); a refused one, or an unreadable box, leaves the last valid swing shown and says
 * which values it keeps.
 */
function update() {
  const start = performance.now();
  if (unreadable.size > 0) {
    showError(null);
    return;
  }
  let run;
  let data;
  try {
    run = new SwingRun(settingsFor(typed));
    data = extract(run);
  } catch (err) {
    if (run) run.free();
    showError(err);
    return;
  }
  const computed = performance.now();
  if (shown) shown.run.free();
  shown = { run, ...data };
  state = { ...typed };
  // Canvases first: they read their boxes' sizes, which is free only before any DOM text changes.
  // The first load draws the charts in view only; the rest follow once that frame is painted.
  renderFigures({ inViewOnly: !restBuilt });
  clearErrors();
  renderReadouts();
  const drawn = performance.now();
  const timing = { compute: computed - start, draw: drawn - computed, total: drawn - start, samples: data.samples };
  page.timings.push(timing);
  page.updates += 1;
  $('status').textContent =
    `${data.samples} samples recomputed in ${timing.compute.toFixed(1)} ms and redrawn in ${timing.draw.toFixed(1)} ms.`;
  writeUrl();
  if (restBuilt) updatePanels();
}

/** The panels that follow the left one's swing: the torque-driven golfer and the ball. */
function updatePanels() {
  updateForward(settingsFor(state));
  feedFlight({ swing: settingsFor(state) });
}

/** Whether the panels below the first screen are built (see `buildRest`); until then `update` skips them. */
let restBuilt = false;

/** Sets `el`'s text only when it differs: an unchanged text then costs no layout. */
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

function renderReadouts() {
  for (const el of document.querySelectorAll('[data-field]')) {
    const figure = shown.figures.get(el.dataset.field);
    // A readout of a figure this module's summary lacks is hidden with its row, not shown empty.
    const row = el.closest('tr') ?? el;
    if (row.hidden !== !figure) row.hidden = !figure;
    if (!figure) continue;
    const inUnits = showFigure(figure);
    setText(el.querySelector('.value'), inUnits.text);
    setText(el.querySelector('.unit'), inUnits.unit);
    if (el.title !== figure.meaning) el.title = figure.meaning;
  }
  const note = $('convention-note');
  const conditions = `Torques and generalised forces computed for ${shown.conditions}.`;
  if (note.dataset.text !== conditions) {
    note.dataset.text = conditions;
    setSymbolText(note, conditions);
  }
  // The table's rows are kept while the figures are the same ones; only their values change.
  const body = $('all-figures');
  const figures = [...shown.figures.values()];
  if (body.rows.length !== figures.length || figures.some((f, i) => body.rows[i].cells[0].dataset.meaning !== f.meaning)) {
    body.replaceChildren(...figures.map((f) => {
      const row = document.createElement('tr');
      row.append(document.createElement('td'), document.createElement('td'));
      row.cells[0].dataset.meaning = f.meaning;
      setSymbolText(row.cells[0], f.meaning);
      return row;
    }));
  }
  figures.forEach((f, i) => {
    const inUnits = showFigure(f);
    setText(body.rows[i].cells[1], `${inUnits.text} ${inUnits.unit}`);
  });
}

function scrubIndex() {
  return Math.round(stickPlayer.fraction() * (shown.samples - 1));
}

/**
 * The charts, declared: each series names its time-series column and, for angles, the factor to the
 * unit on the axis. `kappa: true` charts depend on κ and say which one was used.
 */
let CHARTS = [
  {
    id: 'chart-moments', title: 'Joint torques at hub, lead shoulder and wrist', yLabel: 'joint torque (N·m)', kappa: true,
    series: [
      { label: 'hub (torso turn)', color: COLOR.psi, column: 'tau_hub_N_m' },
      { label: 'lead shoulder', color: COLOR.alpha, column: 'tau_shoulder_N_m' },
      { label: 'wrist release', color: COLOR.beta, column: 'tau_wrist_N_m' },
    ],
  },
  {
    id: 'chart-roll', title: 'Wrist-roll torque; the club head\'s part of the wrist torque', yLabel: 'torque (N·m)', kappa: true,
    series: [
      { label: 'wrist roll', color: COLOR.gamma, column: 'tau_roll_N_m' },
      { label: 'the club head\'s part (× κ)', color: COLOR.beta, column: 'Q_beta_head_N_m', dash: [5, 3] },
    ],
  },
  {
    id: 'chart-joint-power', title: 'Joint powers: torque × the joint\'s angular velocity', yLabel: 'power (W)', kappa: true,
    series: [
      { label: 'hub', color: COLOR.psi, column: 'joint_power_hub_W' },
      { label: 'lead shoulder', color: COLOR.alpha, column: 'joint_power_shoulder_W' },
      { label: 'wrist release', color: COLOR.beta, column: 'joint_power_wrist_W' },
      { label: 'wrist roll', color: COLOR.gamma, column: 'joint_power_roll_W' },
    ],
  },
  {
    id: 'chart-generalised', title: 'The thesis\' moments: generalised forces on the absolute angles', yLabel: 'generalised force (N·m)',
    kappa: true, note: 'on each link\'s angle from the swing plane\'s downward axis: not joint torques',
    series: [
      { label: 'shoulders (ψ)', color: COLOR.psi, column: 'Q_psi_N_m' },
      { label: 'arm (α)', color: COLOR.alpha, column: 'Q_alpha_N_m' },
      { label: 'shaft (β)', color: COLOR.beta, column: 'Q_beta_N_m' },
    ],
  },
  {
    id: 'chart-angles', title: 'Angles of the shoulders, arm, shaft and club-head roll', yLabel: 'angle (°)',
    series: [
      { label: 'shoulders (ψ)', color: COLOR.psi, column: 'psi_rad', scale: DEGREES_PER_RADIAN },
      { label: 'arm (α)', color: COLOR.alpha, column: 'alpha_rad', scale: DEGREES_PER_RADIAN },
      { label: 'shaft (β)', color: COLOR.beta, column: 'beta_rad', scale: DEGREES_PER_RADIAN },
      { label: 'head roll (γ)', color: COLOR.gamma, column: 'gamma_rad', scale: DEGREES_PER_RADIAN },
    ],
  },
  {
    id: 'chart-rates', title: 'Angular velocities', yLabel: 'angular velocity', unit: 'rad/s',
    series: [
      { label: 'shoulders', color: COLOR.psi, column: 'psi_dot_rad_per_s' },
      { label: 'arm', color: COLOR.alpha, column: 'alpha_dot_rad_per_s' },
      { label: 'shaft', color: COLOR.beta, column: 'beta_dot_rad_per_s' },
      { label: 'head roll', color: COLOR.gamma, column: 'gamma_dot_rad_per_s' },
    ],
  },
  {
    id: 'chart-speed', title: 'Club-head and wrist speed', yLabel: 'speed', unit: 'm/s',
    series: [
      { label: 'club head', color: '#6b4c9a', column: 'club_head_speed_m_per_s' },
      { label: 'wrist', color: COLOR.alpha, column: 'wrist_speed_m_per_s', dash: [5, 3] },
    ],
  },
];

/**
 * The charts with only the series whose column the wasm module has (a chart left with none is hidden):
 * a module built before a column existed draws what it can instead of failing.
 */
function availableCharts() {
  const names = new Set(timeSeriesColumns().map((c) => c.name));
  for (const chart of CHARTS) {
    chart.series = chart.series.filter((s) => names.has(s.column));
    $(chart.id).hidden = chart.series.length === 0;
  }
  // Every chart's text alternative: its data as CSV (the ball's and the capture's charts too).
  for (const canvas of document.querySelectorAll('.charts canvas, .flight-charts canvas, .capture-charts canvas, #chart-capture-segments')) {
    addDataLink(canvas);
  }
  CHARTS = CHARTS.filter((chart) => chart.series.length > 0);
}

/** Columns in the unit their chart shows; recomputed only when a new swing arrives, not per scrub. */
function chartSeries(columns) {
  return CHARTS.map((chart) =>
    chart.series.map(({ column, scale, ...style }) => ({
      ...style,
      y: columnShown(scale ? columns[column].map((v) => v * scale) : columns[column], chart.unit),
    })),
  );
}

/** Whether any of `element`'s box lies inside the window (the page's first screen, before any scroll). */
function inView(element) {
  const box = element.getBoundingClientRect();
  return box.bottom > 0 && box.top < window.innerHeight && box.right > 0 && box.left < window.innerWidth;
}

/** Every chart of the prescribed swing and its stick figure; `inViewOnly`: only those on screen. */
function renderFigures({ inViewOnly = false } = {}) {
  const t = shown.columns.t_s;
  const index = scrubIndex();
  CHARTS.forEach((chart, k) => {
    if (inViewOnly && !inView($(chart.id))) return;
    lineChart($(chart.id), {
      title: chart.title,
      note: [chart.note, chart.kappa ? `club-head convention ${shown.convention}` : undefined].filter(Boolean).join('; ') || undefined,
      xLabel: 'time (s)',
      yLabel: chart.unit ? axisLabel(chart.yLabel, chart.unit) : chart.yLabel,
      x: t,
      cursor: t[index],
      series: shown.series[k],
    });
  });
  renderStick(index);
}

function renderStick(index) {
  stickFigure($('stick'), {
    ...shown.stick,
    index,
    time: shown.columns.t_s[index],
    duration: shown.duration,
  });
}

function download() {
  if (shown) saveCsv(shown.run.csv(), 'timeseries.csv');
}

async function share() {
  try {
    await navigator.clipboard.writeText(window.location.href);
    $('status').textContent = 'Link to this setting copied.';
  } catch {
    $('status').textContent = `Link to this setting: ${window.location.href}`;
  }
}

/** A control's name in sentences: the table's, else its label's words (the forward panel's controls). */
function controlName(key) {
  if (!NAMES.has(key)) {
    NAMES.set(key, labelName(key) || key);
  }
  return NAMES.get(key);
}

/**
 * Wires number boxes (with their sliders, where a `KEY-range` exists) and menus to `values()[key]`,
 * calling `changed(key)` after each edit. A slider's value is taken at once; a box's text when typing
 * pauses (TYPING_PAUSE_MS), on Enter or on leaving it, so a half-typed "1" on the way to "110" is never
 * computed. Text that is no number leaves `values()[key]` as it was and is kept, as a sentence naming
 * the control, in `unreadable` (a Map) until the box holds a number again.
 */
function wireControls(values, sliders, choices, changed, unreadable) {
  for (const key of [...sliders, ...choices]) controlName(key);
  for (const key of sliders) {
    const range = $(`${key}-range`);
    const number = $(key);
    range?.addEventListener('input', () => {
      values()[key] = Number(range.value);
      number.value = range.value;
      unreadable.delete(key);
      changed(key);
    });
    let pause = 0;
    const take = () => {
      clearTimeout(pause);
      pause = 0;
      const read = readNumber(number.value, controlName(key));
      if (read.problem) {
        unreadable.set(key, read.problem);
      } else {
        unreadable.delete(key);
        values()[key] = read.value;
        if (range) range.value = String(read.value);
      }
      changed(key);
    };
    number.addEventListener('input', () => {
      clearTimeout(pause);
      pause = setTimeout(take, TYPING_PAUSE_MS);
    });
    number.addEventListener('change', () => {
      if (pause) take();
    });
    number.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') take();
    });
  }
  for (const key of choices) {
    $(key).addEventListener('change', () => {
      values()[key] = $(key).value;
      changed(key);
    });
  }
}

function wire() {
  // `typed` is replaced by a reset, so the controls reach it through a getter.
  wireControls(() => typed, [...SLIDERS, 'samples'], CHOICES, (key) => {
    if (key === 'gravity') showGravity();
    schedule();
  }, unreadable);
  $('reset').addEventListener('click', () => {
    state = { ...pageDefaults };
    typed = { ...state };
    unreadable.clear();
    showControls();
    schedule();
  });
  $('download').addEventListener('click', download);
  $('share').addEventListener('click', share);
  $('url-notice-close').addEventListener('click', () => {
    $('url-notice').hidden = true;
  });
  stickPlayer = player({
    button: $('play'), scrub: $('scrub'), speed: $('speed'),
    duration: () => shown?.duration,
    render: renderFigures,
  });
  window.addEventListener('resize', () => {
    if (shown) renderFigures();
  });
}

/** A labelled control element, as the page's CSS lays it out. */
function controlBox(key, labelText, unit, select) {
  const box = document.createElement('div');
  box.className = select ? 'control select' : 'control';
  box.dataset.param = key;
  const label = document.createElement('label');
  label.htmlFor = key;
  // `_x` in a label marks a subscript: "t_a" is t with subscript a.
  setSymbolText(label, `${labelText} `);
  const unitSpan = document.createElement('span');
  unitSpan.className = 'unit';
  setSymbolText(unitSpan, `(${unit})`);
  label.append(unitSpan);
  box.append(label);
  return box;
}

/**
 * The controls of every input that has one, from swing-core's table (`parameters()`, `choices()`):
 * one fieldset per group, a slider and a number box per number, a menu per choice.
 */
function buildControls() {
  const groups = new Map();
  const fieldset = (name) => {
    if (!groups.has(name)) {
      const set = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = name;
      set.append(legend);
      groups.set(name, set);
    }
    return groups.get(name);
  };
  const sliders = [];
  const capitalised = (text) => text.charAt(0).toUpperCase() + text.slice(1);
  for (const p of parameters()) {
    NAMES.set(p.key, p.control ? nameOf(p.control.label) : capitalised(nameOf(p.meaning.split(/[(:,]/)[0])));
    UNITS.set(p.key, { deg: '°', dimensionless: '' }[p.unit] ?? p.unit);
  }
  for (const c of choices()) NAMES.set(c.key, nameOf(c.label));
  for (const o of choices().find((c) => c.key === 'convention')?.options ?? []) CONVENTION_LABELS.set(o.value, o.label);
  for (const p of parameters()) {
    if (!p.control || p.table !== null) continue;
    const c = p.control;
    const unit = UNITS.get(p.key);
    const box = controlBox(p.key, c.label, unit, false);
    const range = document.createElement('input');
    Object.assign(range, { type: 'range', id: `${p.key}-range`, min: c.min, max: c.max, step: c.step });
    range.setAttribute('aria-label', `${NAMES.get(p.key)}${unit ? ` (${unit})` : ''}, slider`);
    const number = numberBox(p.key);
    // The symbols and the rule stay for researchers, in the tooltip.
    number.title = p.meaning + (p.rule ? ` (${p.rule})` : '');
    box.append(range, number, errorOutput(p.key));
    fieldset(c.group).append(box);
    sliders.push(p.key);
    if (p.default === null) CONTROL_DEFAULTS[p.key] = p.effective;
  }
  const menus = [];
  for (const c of choices()) {
    const box = controlBox(c.key, c.label, c.hint, true);
    const select = document.createElement('select');
    select.id = c.key;
    for (const option of c.options) select.append(new Option(option.label, option.value));
    box.append(select, errorOutput(c.key));
    fieldset(c.group).append(box);
    menus.push(c.key);
  }
  $('input-controls').replaceChildren(...groups.values());
  SLIDERS = sliders;
  CHOICES = [...menus, 'gravity'];
  KEYS = [...SLIDERS, ...CHOICES, 'samples'];
  for (const key of ['gravity', 'samples']) controlName(key);
  UNITS.set('samples', '');
}

async function main() {
  try {
    await init();
  } catch (err) {
    $('general-error').textContent =
      `The page's calculator (a WebAssembly module) could not be loaded: ${err.message}. The page must be opened from a web server, with its module built.`;
    return;
  }
  buildControls();
  availableCharts();
  pageDefaults = { ...CONTROL_DEFAULTS, ...defaults(), ...GRAVITY_DEFAULTS, samples: PAGE_SAMPLES };
  const link = readUrl();
  state = link.values;
  typed = { ...state };
  setBallLinks(link.ball);
  onBallLinkChange(writeUrl);
  showUrlProblems(link.problems);
  page.urlProblems = link.problems;
  showControls();
  wire();
  // The units switch redraws the readouts and the charts that have a unit to convert (web/units.js).
  onUnitsChange(() => {
    if (!shown) return;
    shown.series = chartSeries(shown.columns);
    renderFigures();
    renderReadouts();
  });
  update();
  afterNextPaint(buildRest);
}

/**
 * Runs `task` after the next frame is painted: an animation-frame callback runs before that frame's
 * rendering, and a task it posts runs after it.
 */
function afterNextPaint(task) {
  requestAnimationFrame(() => setTimeout(task, 0));
}

/**
 * The rest of the page, once its first screen is painted: the capture and torque-driven panels, the
 * charts below the first screen and the panels that follow the swing. The first frame waits for none
 * of them (issue 25: interactive within 300 ms of navigation; scripts/bench-page.mjs measures both).
 */
function buildRest() {
  // Milliseconds from navigation (performance's time origin), on the page's own clock.
  page.interactiveMs = performance.now();
  page.chartsInFirstFrame = CHARTS.map((chart) => chart.id).filter((id) => chartState($(id)) !== null);
  initCapture();
  initForward({ wireControls, swingSettings: () => settingsFor(state), page, names: NAMES });
  restBuilt = true;
  if (shown) {
    renderFigures();
    updatePanels();
  }
  page.completeMs = performance.now();
  page.ready = true;
}

main();
