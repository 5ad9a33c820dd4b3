// vpp app: the page. Asks the server (vpp.app.server) for polars and draws them as SVG; no libraries.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
const COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                 "#bcbd22", "#17becf", "#393b79", "#637939"];
const $ = (id) => document.getElementById(id);

const app = {
  design: null, sliders: [], values: {}, solvedValues: {}, base: null, current: null,
  inflight: false, pending: false, t0: null, tornado: null,
};

// ------------------------------------------------------------------ talking to the server
async function post(path, body) {
  const r = await fetch(path, {method: "POST", headers: {"Content-Type": "application/json"},
                               body: JSON.stringify(body)});
  if (!r.ok) {
    let msg = `${r.status} ${r.statusText}`;
    try { msg = (await r.json()).error || msg; } catch (e) { /* not JSON */ }
    throw new Error(msg);
  }
  return r;
}

function setStatus(text, state) { const s = $("status"); s.textContent = text; s.dataset.state = state; }
function showError(msg) { const e = $("error"); e.textContent = msg || ""; e.hidden = !msg; }

// ------------------------------------------------------------------ sliders
function fmt(v, step) { const d = step < 0.01 ? 3 : step < 0.1 ? 2 : step < 1 ? 1 : 0; return Number(v).toFixed(d); }

function buildSliders() {
  const box = $("sliders");
  box.replaceChildren();
  for (const s of app.sliders) {
    const div = document.createElement("div");
    div.className = "slider";
    div.dataset.path = s.path;
    div.innerHTML = `<label><span>${s.label} [${s.unit}]</span>
      <input type="number" class="value" step="any" aria-label="${s.path} value"></label>
      <input type="range" aria-label="${s.path}">`;
    const range = div.querySelector("input[type=range]"), num = div.querySelector("input[type=number]");
    Object.assign(range, {min: s.lo, max: s.hi, step: s.step, value: s.base});
    range.dataset.path = s.path;
    num.value = fmt(s.base, s.step);
    range.addEventListener("input", () => { num.value = fmt(range.value, s.step); });
    range.addEventListener("change", () => setValue(s.path, Number(range.value)));
    num.addEventListener("change", () => setValue(s.path, num.value === "" ? null : Number(num.value)));
    box.appendChild(div);
  }
}

function showValues(values) {
  for (const s of app.sliders) {
    const div = document.querySelector(`.slider[data-path="${CSS.escape(s.path)}"]`);
    const v = s.path in values ? values[s.path] : s.base;
    div.querySelector("input[type=range]").value = v;
    div.querySelector("input[type=number]").value = fmt(v, s.step);
    div.classList.toggle("changed", Math.abs(v - s.base) > 1e-9 * Math.abs(s.base));
  }
}

function setValue(path, value) {
  app.values = {...app.values, [path]: value};
  app.t0 = performance.now();
  requestSolve();
}

// ------------------------------------------------------------------ solving (one request at a time, the latest wins)
async function requestSolve() {
  if (app.inflight) { app.pending = true; return; }
  app.inflight = true;
  const sent = {...app.values}, t0 = app.t0;
  setStatus("solving…", "solving");
  try {
    const r = await (await post("/api/polar", {design: app.design, values: sent})).json();
    app.current = r; app.solvedValues = sent;
    showError(null);
    drawAll();
    requestAnimationFrame(() => {
      const ms = t0 === null ? null : performance.now() - t0;
      const svg = $("polar");
      svg.dataset.key = r.key;
      if (ms !== null) svg.dataset.latencyMs = ms.toFixed(0);
      const fails = r.failed ? `, ${r.failed} point(s) failed to converge` : "";
      setStatus(`solved ${r.key === "base" ? "the file's design" : "design " + r.key} in ${r.solve_seconds.toFixed(2)} s` +
                (ms === null ? "" : `; drawn ${(ms / 1000).toFixed(2)} s after the slider was released`) + fails,
                app.pending ? "solving" : "ready");
    });
  } catch (e) {
    showError(e.message);
    app.values = {...app.solvedValues};  // back to what is on screen
    setStatus("not solved: see the message above", "ready");
  } finally {
    showValues(app.values);
    app.inflight = false;
    if (app.pending) { app.pending = false; requestSolve(); }
  }
}

// ------------------------------------------------------------------ drawing helpers
function el(name, attrs, parent, text) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}
function niceStep(max) { return max <= 3 ? 0.5 : max <= 8 ? 1 : max <= 20 ? 2 : 5; }
const colourOf = (i) => COLOURS[i % COLOURS.length];
const curvePoints = (c) => c.points.filter((p) => p.speed !== null && p.twa !== null);

// ------------------------------------------------------------------ the polar
function drawPolar() {
  const svg = $("polar"); svg.replaceChildren();
  const shown = [app.current, $("overlay").checked ? app.base : null].filter(Boolean);
  const vmax = Math.max(1, ...shown.map((r) => r.max_speed || 0));
  const step = niceStep(vmax), top = Math.ceil(vmax / step) * step;
  const cx = 50, cy = 280, R = 250, k = R / top;
  Object.assign(svg.dataset, {cx, cy, pxPerKn: k});
  const xy = (twa, v) => [cx + k * v * Math.sin(twa * Math.PI / 180), cy - k * v * Math.cos(twa * Math.PI / 180)];
  for (let v = step; v <= top + 1e-9; v += step) {
    el("path", {d: `M ${cx} ${cy - k * v} A ${k * v} ${k * v} 0 0 1 ${cx} ${cy + k * v}`, fill: "none", stroke: "#ddd"}, svg);
    el("text", {x: cx - 4, y: cy - k * v + 4, "text-anchor": "end"}, svg, `${v}`);
  }
  for (let a = 0; a <= 180; a += 30) {
    const [x, y] = xy(a, top);
    el("line", {x1: cx, y1: cy, x2: x, y2: y, stroke: "#e4e4e4"}, svg);
    const [lx, ly] = xy(a, top * 1.05);
    el("text", {x: lx, y: ly + 4, "text-anchor": "middle"}, svg, `${a}°`);
  }
  const legend = $("legend"); legend.replaceChildren();
  const draw = (r, design) => r.curves.forEach((c, i) => {
    const g = el("g", {"data-design": design, "data-tws": c.tws}, svg);
    const pts = curvePoints(c);
    el("polyline", {points: pts.map((p) => xy(p.twa, p.speed).join(",")).join(" "), fill: "none",
                    stroke: colourOf(i), "stroke-width": design === "base" ? 1 : 2,
                    "stroke-dasharray": design === "base" ? "5 4" : "none", opacity: design === "base" ? 0.7 : 1}, g);
    for (const p of c.points) {
      if (p.speed === null) {  // a failed point is shown, never left out
        const [x, y] = xy(p.twa, 0.5 * top);
        el("text", {x, y, class: "failed", "data-design": design, "data-tws": c.tws, "data-twa": p.twa,
                    fill: "#b00020"}, g, "✕");
        continue;
      }
      const [x, y] = xy(p.twa, p.speed);
      el("circle", {cx: x, cy: y, r: p.point === "grid" ? 2.5 : 4, fill: p.point === "grid" ? colourOf(i) : "#fff",
                    stroke: colourOf(i), class: "pt", "data-design": design, "data-tws": c.tws, "data-twa": p.twa,
                    "data-speed": p.speed, "data-point": p.point}, g)
        .appendChild(el("title", {}, null, `${c.tws} kn TWS, ${p.twa.toFixed(1)}°: ${p.speed.toFixed(2)} kn (${p.sail_set}, ${p.point})`));
    }
    if (design === "current") {
      const s = document.createElement("span");
      s.innerHTML = `<b style="color:${colourOf(i)}">━</b> ${c.tws} kn`;
      legend.appendChild(s);
    }
  });
  if ($("overlay").checked && app.base && app.current !== app.base) draw(app.base, "base");
  draw(app.current, "current");
}

// ------------------------------------------------------------------ the VMG figure
function drawVmg() {
  const svg = $("vmg-chart"); svg.replaceChildren();
  const shown = [app.current, $("overlay").checked ? app.base : null].filter(Boolean);
  const tws = app.current.curves.map((c) => c.tws);
  const vals = shown.flatMap((r) => r.curves.flatMap((c) => [c.beat && c.beat.vmg, c.run && c.run.vmg])).filter((v) => v);
  const vmax = Math.max(1, ...vals), step = niceStep(vmax), top = Math.ceil(vmax / step) * step;
  const x0 = 45, x1 = 500, y0 = 270, y1 = 15, t0 = Math.min(...tws), t1 = Math.max(...tws);
  const X = (t) => x0 + (t1 > t0 ? (t - t0) / (t1 - t0) : 0.5) * (x1 - x0), Y = (v) => y0 - v / top * (y0 - y1);
  for (let v = 0; v <= top + 1e-9; v += step) {
    el("line", {x1: x0, x2: x1, y1: Y(v), y2: Y(v), stroke: "#eee"}, svg);
    el("text", {x: x0 - 5, y: Y(v) + 4, "text-anchor": "end"}, svg, `${v}`);
  }
  for (const t of tws) el("text", {x: X(t), y: y0 + 16, "text-anchor": "middle"}, svg, `${t}`);
  el("text", {x: x1, y: y0 + 28, "text-anchor": "end"}, svg, "TWS [kn]");
  const series = [["beat", "#1f77b4"], ["run", "#d62728"]];
  const draw = (r, design) => series.forEach(([kind, colour]) => {
    const pts = r.curves.filter((c) => c[kind]).map((c) => [c.tws, c[kind].vmg]);
    el("polyline", {points: pts.map(([t, v]) => `${X(t)},${Y(v)}`).join(" "), fill: "none", stroke: colour,
                    "stroke-width": design === "base" ? 1 : 2, "stroke-dasharray": design === "base" ? "5 4" : "none"}, svg);
    for (const [t, v] of pts) {
      el("circle", {cx: X(t), cy: Y(v), r: 3, fill: colour, class: "vmg", "data-design": design, "data-series": kind,
                    "data-tws": t, "data-vmg": v}, svg);
    }
  });
  if ($("overlay").checked && app.base && app.current !== app.base) draw(app.base, "base");
  draw(app.current, "current");
  el("text", {x: x1, y: y1 + 10, "text-anchor": "end", fill: "#1f77b4"}, svg, "beat VMG");
  el("text", {x: x1, y: y1 + 24, "text-anchor": "end", fill: "#d62728"}, svg, "run VMG");
}

// ------------------------------------------------------------------ the table
function cell(value, base, digits, field, tws) {
  const td = document.createElement("td");
  td.dataset.field = field; td.dataset.tws = tws;
  if (value === null || value === undefined) { td.textContent = "failed"; return td; }
  td.dataset.value = value;
  td.textContent = value.toFixed(digits);
  if (base !== null && base !== undefined && app.current !== app.base) {
    const d = value - base, small = document.createElement("small");
    small.textContent = ` (${d >= 0 ? "+" : ""}${d.toFixed(digits)})`;
    td.appendChild(small);
  }
  return td;
}

function drawTable() {
  const body = $("vmg").querySelector("tbody"); body.replaceChildren();
  const baseOf = (t) => app.base && app.base.curves.find((c) => c.tws === t);
  for (const c of app.current.curves) {
    const b = baseOf(c.tws) || {}, tr = document.createElement("tr");
    tr.appendChild(cell(c.tws, null, 0, "tws", c.tws));
    tr.appendChild(cell(c.beat && c.beat.twa, b.beat && b.beat.twa, 1, "beat_angle", c.tws));
    tr.appendChild(cell(c.beat && c.beat.vmg, b.beat && b.beat.vmg, 3, "beat_vmg", c.tws));
    tr.appendChild(cell(c.run && c.run.twa, b.run && b.run.twa, 1, "run_angle", c.tws));
    tr.appendChild(cell(c.run && c.run.vmg, b.run && b.run.vmg, 3, "run_vmg", c.tws));
    tr.appendChild(cell(c.wl_s_per_nm, b.wl_s_per_nm, 1, "wl", c.tws));
    tr.appendChild(cell(c.cr_s_per_nm, b.cr_s_per_nm, 1, "cr", c.tws));
    body.appendChild(tr);
  }
}

// ------------------------------------------------------------------ the tornado
function drawTornado() {
  const svg = $("tornado"); svg.replaceChildren();
  if (!app.tornado) {
    el("text", {x: 260, y: 160, "text-anchor": "middle"}, svg, "press “compute for this design”");
    return;
  }
  const tws = Number($("tornado-tws").value), metric = $("tornado-metric").value;
  const rows = app.tornado.rows.filter((r) => r.tws === tws && r[metric] !== null)
    .sort((a, b) => Math.abs(b[metric]) - Math.abs(a[metric]));
  const vmax = Math.max(1e-12, ...rows.map((r) => Math.abs(r[metric])));
  const mid = 320, half = 140, h = Math.min(24, 290 / Math.max(1, rows.length));
  el("line", {x1: mid, x2: mid, y1: 10, y2: 10 + h * rows.length, stroke: "#999"}, svg);
  rows.forEach((r, i) => {
    const v = r[metric], w = Math.abs(v) / vmax * half, y = 12 + i * h;
    el("rect", {x: v < 0 ? mid - w : mid, y, width: w, height: h - 4, fill: v < 0 ? "#d62728" : "#2ca02c",
                class: "bar", "data-param": r.param, "data-value": v}, svg);
    el("text", {x: 150, y: y + h / 2 + 2, "text-anchor": "end"}, svg, r.param);
    el("text", {x: v < 0 ? mid - w - 4 : mid + w + 4, y: y + h / 2 + 2, "text-anchor": v < 0 ? "end" : "start"},
       svg, v.toPrecision(2));
  });
}

function drawAll() {
  if (!app.current) return;
  drawPolar(); drawVmg(); drawTable();
  const sel = $("tornado-tws"), keep = sel.value;
  sel.replaceChildren(...app.current.curves.map((c) => new Option(`${c.tws} kn`, c.tws)));
  if (keep) sel.value = keep;
  drawTornado();
}

// ------------------------------------------------------------------ sensitivity, downloads, opening a file
async function computeTornado() {
  setStatus("computing the sensitivities (one implicit-function solve per point and particular)…", "solving");
  try {
    app.tornado = await (await post("/api/sensitivity", {design: app.design, values: app.solvedValues})).json();
    showError(null);
    drawTornado();
    setStatus("sensitivities of the design on screen, per 1 % of each particular", "ready");
  } catch (e) { showError(e.message); setStatus("sensitivities not computed", "ready"); }
}

async function download() {
  try {
    const r = await post("/api/export", {design: app.design, values: app.solvedValues, format: $("export-format").value});
    const name = (/filename="([^"]+)"/.exec(r.headers.get("Content-Disposition") || "") || [])[1] || "polar";
    const a = document.createElement("a");
    a.href = URL.createObjectURL(await r.blob()); a.download = name;
    document.body.appendChild(a); a.click(); a.remove();
    showError(null);
  } catch (e) { showError(e.message); }
}

function start(state) {
  Object.assign(app, {design: state.design, sliders: state.sliders, values: {}, solvedValues: {}, base: null,
                      current: null, tornado: null, t0: null});
  $("boat-name").textContent = state.boat; $("boat-file").textContent = state.file;
  $("export-format").replaceChildren(...Object.entries(state.exports).map(([k, v]) => new Option(v, k)));
  buildSliders();
  return requestSolve().then(() => { app.base = app.current; drawAll(); });
}

async function openFile(file) {
  try {
    const text = await file.text();
    const state = await (await post("/api/open", {name: file.name, text})).json();
    showError(null);
    await start(state);
  } catch (e) { showError(e.message); }
}

window.addEventListener("DOMContentLoaded", async () => {
  $("reset").addEventListener("click", () => { app.values = {}; app.t0 = performance.now(); requestSolve(); });
  $("overlay").addEventListener("change", drawAll);
  $("export").addEventListener("click", download);
  $("sensitivity").addEventListener("click", computeTornado);
  $("tornado-tws").addEventListener("change", drawTornado);
  $("tornado-metric").addEventListener("change", drawTornado);
  $("open-file").addEventListener("change", (ev) => { if (ev.target.files[0]) openFile(ev.target.files[0]); });
  try {
    const r = await fetch("/api/state");
    await start(await r.json());
  } catch (e) { showError(e.message); }
});
