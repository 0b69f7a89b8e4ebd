// hoverlta explore: the page. Its state is its query string (location.search); every
// change asks the server for the views of the edited vehicle (/api/view) and draws them
// with plotly.js. Text from the server (names, descriptions, messages, notes) is set as
// text (textContent), never as HTML; text handed to plotly is escaped (plotly reads a
// few tags in labels).
"use strict";

(function () {
  const $ = (id) => document.getElementById(id);
  const params = new URLSearchParams(location.search);
  let current = null;          // the last good view
  let inflight = false, pending = false;
  let builtFor = "";           // vehicle key + units the controls were built for
  const timings = [];          // per update: server and client times [ms]
  window.__explorer = { timings, updates: 0, ready: false };

  // ---------------------------------------------------------------- formatting
  function fmt(x, digits) {    // Python's "%.{digits}g": what `hoverlta analyze` prints
    if (x === null || x === undefined || !isFinite(x)) return "-";
    if (x === 0) return "0";
    const e = Math.floor(Math.log10(Math.abs(x)));
    let s;
    if (e < -4 || e >= digits) {
      s = x.toExponential(digits - 1);
      let [m, ex] = s.split("e");
      if (m.includes(".")) m = m.replace(/0+$/, "").replace(/\.$/, "");
      const sign = ex[0] === "-" ? "-" : "+";
      ex = ex.replace(/^[+-]/, "");
      return m + "e" + sign + (ex.length < 2 ? "0" + ex : ex);
    }
    s = x.toPrecision(digits);
    if (s.includes(".")) s = s.replace(/0+$/, "").replace(/\.$/, "");
    return s;
  }
  const esc = (s) => String(s).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === null || v === undefined || v === false) continue;
      if (k === "class") e.className = v; else if (k === "text") e.textContent = v;
      else if (k.startsWith("data-")) e.setAttribute(k, v); else e[k] = v;
    }
    for (const c of children) e.append(c);
    return e;
  }

  // ---------------------------------------------------------------- state and requests
  function query() { return params.toString().replace(/\+/g, "%20"); }
  function setParam(key, value) {
    if (value === null || value === "") {
      if (!params.has(key)) return;  // nothing changed: no update (Enter and change both fire)
      params.delete(key);
    } else {
      if (params.get(key) === value) return;
      params.set(key, value);
    }
    schedule();
  }
  function schedule() {
    history.replaceState(null, "", "?" + query());
    $("download").href = "/api/download?" + query();
    if (inflight) { pending = true; return; }
    update();
  }
  async function update() {
    inflight = true; pending = false;
    const t0 = performance.now();
    $("status").textContent = "computing…"; $("status").classList.add("busy");
    let res, data;
    try {
      res = await fetch("/api/view?" + query(), { headers: { Accept: "application/json" } });
    } catch (err) {
      showBanner("The explorer's server does not answer (stopped?): " + err);
      inflight = false; return;
    }
    try { data = await res.json(); } catch (err) { data = { error: { message: `HTTP ${res.status}: the server's answer is not JSON`, problems: [] } }; }
    const t1 = performance.now();
    if (res.ok) await render(data, t0, t1); else renderError(data, res.status);
    inflight = false;
    window.__explorer.updates += 1;
    window.__explorer.ready = true;
    document.body.dataset.updates = String(window.__explorer.updates);  // for tests: no eval
    document.body.dataset.state = res.ok ? "ok" : "error";
    if (pending) update();
  }

  function showBanner(text) { const b = $("error-banner"); b.textContent = text; b.hidden = !text; }

  // ---------------------------------------------------------------- controls
  function valueText(c, x) { return x === null || x === undefined ? "" : fmt(x, 5); }
  function controlQueryValue(c, text) {
    text = text.trim();
    if (!text) return null;
    if (c.kind === "choice" || c.kind === "number") return text;
    return /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(text) ? text + " " + c.unit : text;
  }
  function sameAsDefault(c, x) {
    if (c.default === null || c.default === undefined) return false;
    return Math.abs(x - c.default) <= 1e-9 * Math.max(1, Math.abs(c.default));
  }
  function scalarControl(c) {
    const wrap = el("div", { class: "ctl", "data-key": c.key, title: c.description });
    wrap.append(el("span", { class: "label", text: c.label }));
    if (c.kind === "choice") {
      const sel = el("select", { class: "choice", "data-key": c.key });
      for (const ch of c.choices) sel.append(el("option", { value: ch, text: ch }));
      sel.addEventListener("change", () => setParam(c.key, sel.value === c.default ? null : sel.value));
      wrap.append(sel, el("span"));
    } else {
      const range = el("input", { type: "range", class: "range" });
      const text = el("input", { type: "text", class: "text", spellcheck: false });
      range.addEventListener("input", () => {
        const x = parseFloat(range.value);
        text.value = valueText(c, x);
        setParam(c.key, sameAsDefault(c, x) ? null : controlQueryValue(c, range.value));
      });
      text.addEventListener("change", () => setParam(c.key, controlQueryValue(c, text.value)));
      text.addEventListener("keydown", (ev) => { if (ev.key === "Enter") text.dispatchEvent(new Event("change")); });
      wrap.append(range, text, el("span", { class: "unit", text: c.unit || "" }));
    }
    const reset = el("button", { type: "button", class: "reset", title: "back to the base vehicle's value", text: "↺" });
    reset.addEventListener("click", () => setParam(c.key, null));
    wrap.append(reset, el("div", { class: "error" }));
    return wrap;
  }
  function rotorCell(c) {
    const td = el("td", { "data-key": c.key, title: c.description });
    const text = el("input", { type: "text", class: "text", spellcheck: false });
    text.addEventListener("change", () => setParam(c.key, controlQueryValue(c, text.value)));
    text.addEventListener("keydown", (ev) => { if (ev.key === "Enter") text.dispatchEvent(new Event("change")); });
    td.append(text, el("span", { class: "result" }));
    return td;
  }
  function buildControls(controls) {
    for (const g of ["mass", "rotors", "model"]) $("group-" + g).replaceChildren();
    for (const c of controls) if (c.group !== "rotor") $("group-" + c.group).append(scalarControl(c));
    const rotors = [...new Set(controls.filter((c) => c.group === "rotor").map((c) => c.rotor))];
    const fields = ["x", "y", "z", "diameter", "twist"];
    const byKey = Object.fromEntries(controls.map((c) => [c.key, c]));
    const table = $("rotor-table");
    const head = el("tr", {}, el("th", { text: "rotor" }));
    for (const f of fields) {
      const c = byKey[`rotor.${rotors[0]}.${f}`];
      head.append(el("th", { text: `${f === "diameter" ? "D" : f} [${c.unit}]`, title: c.description }));
    }
    table.replaceChildren(el("thead", {}, head));
    const body = el("tbody");
    for (const r of rotors) {
      const tr = el("tr", {}, el("td", { class: "name", text: r }));
      for (const f of fields) tr.append(rotorCell(byKey[`rotor.${r}.${f}`]));
      body.append(tr);
    }
    table.append(body);
  }
  function controlNode(key) { return document.querySelector(`[data-key="${CSS.escape(key)}"]`); }
  function fillControls(controls) {
    for (const c of controls) {
      const node = controlNode(c.key);
      if (!node) continue;
      const edited = params.has(c.key);
      node.classList.toggle("edited", edited);
      if (c.kind === "choice") { node.querySelector("select").value = c.value; continue; }
      const text = node.querySelector("input.text");
      if (document.activeElement !== text) {
        text.value = valueText(c, c.value);
        text.placeholder = c.default === null ? "differ" : "";
      }
      const range = node.querySelector("input.range");
      if (range && document.activeElement !== range) {
        range.min = c.min; range.max = c.max; range.step = c.step;
        range.value = c.value === null ? (c.min + c.max) / 2 : c.value;
      }
      const result = node.querySelector(".result");
      if (result) {
        const moved = c.result !== undefined && c.value !== null && Math.abs(c.result - c.value) > 1e-9 * Math.max(1, Math.abs(c.value));
        result.textContent = moved ? "→ " + fmt(c.result, 5) : "";
      }
    }
  }
  function clearFieldErrors() {
    for (const n of document.querySelectorAll(".bad")) n.classList.remove("bad");
    for (const n of document.querySelectorAll(".ctl .error, td .error")) n.textContent = "";
    $("rotor-errors").replaceChildren();
    $("response-error").textContent = "";
  }
  function showFieldErrors(problems) {
    for (const p of problems) {
      for (const key of p.controls || []) {
        const node = key === "mixing" || key === "amplitude" || key === "duration" || key === "model"
          ? null : controlNode(key);
        if (key === "mixing" || key === "amplitude" || key === "duration" || key === "model") {
          $("response-error").textContent = p.text;
          continue;
        }
        if (!node) continue;
        node.classList.add("bad");
        const line = p.text;
        if (node.tagName === "TD") {  // a rotor cell: the message under the rotor table
          const list = $("rotor-errors");
          if (![...list.children].some((li) => li.textContent === line)) list.append(el("li", { text: line }));
          continue;
        }
        const box = node.querySelector(".error");
        if (box && !box.textContent.includes(line)) box.textContent += (box.textContent ? "\n" : "") + line;
      }
    }
  }

  // ---------------------------------------------------------------- tables
  function table(id, headers, rows) {
    const t = $(id);
    const head = el("tr");
    for (const h of headers) head.append(el("th", { text: h.label, class: h.text ? "text" : "", title: h.title || "" }));
    const body = el("tbody");
    for (const r of rows) {
      const tr = el("tr", { "data-row": r.key || "" });
      r.cells.forEach((c, i) => tr.append(el("td", { text: c.text, class: [headers[i].cls || "", c.cls || "", headers[i].text ? "text" : ""].join(" ").trim() })));
      body.append(tr);
    }
    t.replaceChildren(el("thead", {}, head), body);
  }
  function modesTable(id, modes) {
    table(id, [
      { label: "axis", text: true }, { label: "mode", text: true, cls: "mode" },
      { label: "eigenvalue [1/s]" }, { label: "ω_n [rad/s]" }, { label: "ζ [-]", cls: "zeta" },
      { label: "period [s]", cls: "period" }, { label: "time constant [s]", cls: "tau" },
    ], modes.map((m) => {
      const [re, im] = m.eigenvalue;
      const ev = m.at_origin ? "0 (origin)" : fmt(re, 4) + (im ? ` ± ${fmt(im, 4)}j` : "");
      return { key: m.axis + ":" + m.name, cells: [
        { text: m.axis }, { text: m.name }, { text: ev }, { text: fmt(m.natural_frequency, 4) },
        { text: fmt(m.damping_ratio, 3), cls: m.damping_ratio !== null && m.damping_ratio < 0 ? "neg" : "" },
        { text: fmt(m.period, 4) }, { text: fmt(m.time_constant, 4) },
      ] };
    }));
  }
  const DOT = { u_dot: "u̇_DC", w_dot: "ẇ_DC", q_dot: "q̇", v_dot: "v̇_DC", p_dot: "ṗ", r_dot: "ṙ" };
  function table2(t2) {
    const headers = [{ label: "mixing", text: true }];
    t2.columns.forEach((c) => headers.push({ label: DOT[c] || c, title: c }));
    table("table2", headers, t2.rows.map((r) => ({ key: r.mixing, cells: [{ text: r.mixing.replace(/_/g, " ") },
      ...(r.values === null ? t2.columns.map(() => ({ text: "n/a", cls: "na" })) : r.values.map((x) => ({ text: fmt(x, 3) })))] })));
    const units = el("tr", { class: "units" }, el("th", { class: "text", text: "unit" }), ...t2.units.map((u) => el("th", { text: u })));
    $("table2").querySelector("thead").append(units);
  }
  function margins(m) {
    $("rotor-load").textContent = `rotor load M g − F_B = ${fmt(m.rotor_load, 5)} ${m.force_unit}`;
    table("margins-table", [{ label: "maximum thrust", text: true }, { label: `thrust [${m.force_unit}]` }, { label: `margin [${m.force_unit}]` }],
      m.cases.map((c) => ({ key: c.case, cells: [{ text: c.case }, { text: fmt(c.max_thrust, 5) },
        { text: fmt(c.margin, 5), cls: c.margin !== null && c.margin < 0 ? "neg" : "" }] })));
    table("rotor-power-table", [{ label: "rotor", text: true }, { label: `trim thrust [${m.force_unit}]` },
      { label: `shaft power [${m.power_unit}]` }, { label: `installed [${m.power_unit}]` }, { label: "used [%]" }],
      m.rotors.map((r) => ({ key: r.rotor, cells: [{ text: r.rotor }, { text: fmt(r.thrust, 5) }, { text: fmt(r.shaft_power, 4) },
        { text: fmt(r.installed_power, 4) }, { text: r.power_used === null ? "-" : fmt(100 * r.power_used, 3),
          cls: r.power_used > 1 ? "neg" : "" }] })));
  }
  const GLYPH = { CG: "●", CB: "○", DC_longitudinal: "◆", DC_lateral: "■", IC_longitudinal: "▲", IC_lateral: "▼", tail: "✖" };
  function pointsTable(d) {
    const u = d.unit;
    table("points-table", [{ label: "point", text: true }, { label: `x [${u}]` }, { label: `y [${u}]` }, { label: `z [${u}]` }],
      [...d.points.map((p) => ({ key: p.key, cells: [{ text: `${GLYPH[p.key] || "•"} ${p.label}` }, ...p.position.map((x) => ({ text: fmt(x, 4) }))] })),
       ...d.hubs.map((h) => ({ key: h.name, cells: [{ text: `• ${h.name} hub` }, ...h.position.map((x) => ({ text: fmt(x, 4) }))] }))]);
    const rows = $("points-table").querySelectorAll("tbody tr");
    d.points.forEach((p, i) => {  // the glyph in the point's colour: the drawing's legend
      const cell = rows[i].firstChild, s = POINT[p.key];
      if (!s) return;
      const g = el("span", { class: "glyph", text: GLYPH[p.key] || "•" });
      g.style.color = s.color === "#111" || p.key === "CB" ? s.line : s.color;
      cell.replaceChildren(g, " " + p.label);
      cell.title = p.description;
    });
  }

  // ---------------------------------------------------------------- plots
  const CONFIG = { displaylogo: false, responsive: true, modeBarButtonsToRemove: ["lasso2d", "select2d"] };
  const POINT = {
    CG: { symbol: "circle", color: "#111", line: "#111" }, CB: { symbol: "circle-open", color: "#00838f", line: "#00838f" },
    DC_longitudinal: { symbol: "diamond", color: "#d62728", line: "#7f1010" },
    DC_lateral: { symbol: "square", color: "#1f77b4", line: "#0d3a5c" },
    IC_longitudinal: { symbol: "triangle-up", color: "#ff9896", line: "#d62728" },
    IC_lateral: { symbol: "triangle-down", color: "#aec7e8", line: "#1f77b4" },
    tail: { symbol: "x", color: "#8c8c8c", line: "#333" },
  };
  const PART = {
    hull: { line: { color: "#4a5561", width: 1.4 }, fill: "toself", fillcolor: "rgba(170,185,200,0.25)" },
    fin: { line: { color: "#4a5561", width: 1 }, fill: "toself", fillcolor: "rgba(120,135,150,0.35)" },
    rotor: { line: { color: "#1c5d99", width: 2.2 } },
    strut: { line: { color: "#8a96a3", width: 1, dash: "dot" } },
  };
  // the three views in one figure (one layout pass): side top left, top below it with the
  // same x range, front on the right; the legend of the points in the free corner
  const VIEW = {
    side: { ax: "", title: "side (nose right)", x: "x", y: "height −z", xrev: false, yrev: false, xd: [0, 0.72], yd: [0.56, 1] },
    top: { ax: "2", title: "top (nose right, right side down)", x: "x", y: "y", xrev: false, yrev: true, xd: [0, 0.72], yd: [0, 0.44] },
    front: { ax: "3", title: "front (looking aft)", x: "y", y: "height −z", xrev: true, yrev: false, xd: [0.78, 1], yd: [0.56, 1] },
  };
  function drawingPlot(d) {
    const traces = [];
    const layout = { margin: { l: 52, r: 6, t: 8, b: 36 }, font: { size: 10 }, paper_bgcolor: "#fff", plot_bgcolor: "#fff",
      showlegend: false,
      uirevision: "drawing" };
    for (const [name, v] of Object.entries(VIEW)) {
      const xa = "x" + v.ax, ya = "y" + v.ax;
      for (const part of ["hull", "fin", "strut", "rotor"]) {  // one trace per kind of part
        const xs = [], ys = [], texts = [];
        for (const p of d.views[name]) {
          if (p.part !== part) continue;
          if (xs.length) { xs.push(null); ys.push(null); texts.push(null); }
          xs.push(...p.x); ys.push(...p.y);
          for (let i = 0; i < p.x.length; i++) texts.push(p.info ? esc(p.info) : esc(p.name));
        }
        if (!xs.length) continue;
        traces.push({ type: "scatter", mode: "lines", x: xs, y: ys, xaxis: xa, yaxis: ya, showlegend: false,
          hoverinfo: part === "rotor" ? "text" : "skip", text: texts, ...PART[part] });
      }
      traces.push({ type: "scatter", mode: name === "top" ? "markers+text" : "markers", x: d.hubs.map((h) => h[name][0]),
        y: d.hubs.map((h) => h[name][1]), xaxis: xa, yaxis: ya, showlegend: false, textposition: "bottom center",
        textfont: { size: 10, color: "#1c5d99" }, marker: { symbol: "circle", size: 5, color: "#1c5d99" },
        text: d.hubs.map((h) => esc(h.name)), hovertemplate: "%{text} hub<br>(%{x:.4g}, %{y:.4g}) " + esc(d.unit) + "<extra></extra>" });
      const st = d.points.map((p) => POINT[p.key] || { symbol: "circle", color: "#555", line: "#555" });
      traces.push({ type: "scatter", mode: "markers", x: d.points.map((p) => p[name][0]), y: d.points.map((p) => p[name][1]),
        xaxis: xa, yaxis: ya, showlegend: false, text: d.points.map((p) => esc(p.description)),
        marker: { symbol: st.map((s) => s.symbol), size: 9, color: st.map((s) => s.color), line: { color: st.map((s) => s.line), width: 1.5 } },
        hovertemplate: "%{text}<br>(%{x:.4g}, %{y:.4g}) " + esc(d.unit) + "<extra></extra>" });
      const xr = name === "front" ? null : (v.xrev ? [d.x_range[1], d.x_range[0]] : d.x_range);
      layout["xaxis" + v.ax] = { domain: v.xd, anchor: ya, title: { text: `<b>${v.title}</b>   ${v.x} [${esc(d.unit)}]`, font: { size: 11 }, standoff: 2 },
        autorange: xr ? false : (v.xrev ? "reversed" : true), range: xr || undefined, zeroline: false, gridcolor: "#eef0f3" };
      layout["yaxis" + v.ax] = { domain: v.yd, anchor: xa, title: { text: `${v.y} [${esc(d.unit)}]`, font: { size: 11 }, standoff: 2 },
        autorange: v.yrev ? "reversed" : true, scaleanchor: xa, scaleratio: 1, zeroline: false, gridcolor: "#eef0f3" };
    }
    return Plotly.react("drawing", traces, layout, CONFIG);
  }
  function splane(roots) {
    const mk = (list, name, symbol, color, size) => ({
      type: "scatter", mode: "markers", name, x: list.map((r) => r.re), y: list.map((r) => r.im),
      text: list.map((r) => esc(`${r.axis} ${r.name}, ζ = ${fmt(r.damping_ratio, 3)}`)),
      hovertemplate: "%{text}<br>%{x:.4g} %{y:+.4g}j 1/s<extra></extra>",
      marker: { symbol, color, size, line: { width: 1.5, color } },
    });
    const dec = roots.decoupled;
    const traces = [
      mk(dec.filter((r) => r.axis === "longitudinal"), "longitudinal (Eq. 8)", "circle-open", "#d62728", 10),
      mk(dec.filter((r) => r.axis === "lateral"), "lateral (Eq. 9)", "square-open", "#1f77b4", 10),
      mk(roots.coupled, "coupled 8-state", "x-thin", "#222", 8),
    ];
    const layout = {
      margin: { l: 56, r: 10, t: 8, b: 40 }, font: { size: 11 },
      xaxis: { title: { text: "Re s [1/s]" }, zeroline: true, zerolinecolor: "#888", gridcolor: "#eef0f3" },
      yaxis: { title: { text: "Im s [rad/s]" }, zeroline: true, zerolinecolor: "#888", gridcolor: "#eef0f3" },
      legend: { orientation: "h", y: 1.08, x: 0 }, paper_bgcolor: "#fff", plot_bgcolor: "#fff", uirevision: "splane",
    };
    return Plotly.react("splane", traces, layout, CONFIG);
  }
  const OUT_GROUPS = [["u_DC", "w_DC", "v_DC"], ["q", "p", "r"], ["theta", "phi", "psi"]];
  const OUT_LABEL = { u_DC: "u_DC", w_DC: "w_DC (down)", v_DC: "v_DC", p: "p", q: "q", r: "r", theta: "θ", phi: "φ", psi: "ψ" };
  const OUT_COLOR = ["#d62728", "#1f77b4", "#2ca02c"];
  const OUT_TITLE = ["velocity of the DC", "angular rate", "attitude"];
  function response(r) {
    const traces = [];
    const layout = { margin: { l: 60, r: 10, t: 8, b: 40 }, font: { size: 11 }, paper_bgcolor: "#fff", plot_bgcolor: "#fff",
      uirevision: "response", legend: { x: 1.01, xanchor: "left", y: 1, tracegroupgap: 40, font: { size: 11 } },
      xaxis: { title: { text: "time [s]" }, anchor: "y3", gridcolor: "#eef0f3" } };
    OUT_GROUPS.forEach((g, i) => {
      const ax = i === 0 ? "" : String(i + 1);
      const unit = r.outputs[g[0]].unit;
      const domain = [[0.69, 1], [0.355, 0.645], [0, 0.31]][i];
      g.forEach((o, j) => traces.push({ type: "scatter", mode: "lines", x: r.t, y: r.outputs[o].values, name: OUT_LABEL[o],
        legendgroup: OUT_TITLE[i], legendgrouptitle: j === 0 ? { text: OUT_TITLE[i] } : undefined,
        xaxis: "x", yaxis: "y" + ax, line: { color: OUT_COLOR[j], width: 1.6 },
        hovertemplate: `${OUT_LABEL[o]} = %{y:.4g} ${esc(unit)}<br>t = %{x:.4g} s<extra></extra>` }));
      layout["yaxis" + ax] = { domain, title: { text: `${OUT_TITLE[i]} [${esc(unit)}]`, font: { size: 11 } },
        zeroline: true, zerolinecolor: "#aaa", gridcolor: "#eef0f3", anchor: "x" };
    });
    return Plotly.react("response", traces, layout, CONFIG);
  }

  // ---------------------------------------------------------------- rendering
  const nextFrame = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
  const onScreen = { drawing: true, splane: true, response: true };  // until the observer says
  const deferred = {};  // plot id -> its drawing with the latest data
  const observer = new IntersectionObserver((entries) => {
    for (const e of entries) {
      onScreen[e.target.id] = e.isIntersecting;
      if (e.isIntersecting && deferred[e.target.id]) { const draw = deferred[e.target.id]; delete deferred[e.target.id]; draw(); }
    }
  }, { rootMargin: "300px 0px" });
  for (const id of Object.keys(onScreen)) observer.observe($(id));
  async function render(d, t0, t1) {
    const r0 = performance.now();
    current = d;
    clearFieldErrors(); showBanner("");
    $("main").classList.remove("stale");
    if (!params.get("vehicle")) { params.set("vehicle", d.vehicle.key); history.replaceState(null, "", "?" + query()); }
    $("download").href = "/api/download?" + query();
    const v = d.vehicle;
    document.title = `${v.name} · hoverlta explore`;
    $("title").textContent = `${v.name}: ${v.rotors.length} rotors, payload ${fmt(v.payload, 5)} ${d.units.payload}, β = ${fmt(v.beta, 4)}, ${v.rotor_model} rotor model, ${v.dc_convention} DC`;
    $("vehicle-description").textContent = v.description || "";
    fillVehicleSelect(d.bundled, v);
    $("units").value = d.units.system;
    const sig = v.key + "|" + d.units.system + "|" + v.rotors.join(",");
    if (sig !== builtFor) { buildControls(d.controls); builtFor = sig; }
    fillControls(d.controls);
    const w = $("warnings");
    w.textContent = d.warnings.map((x) => "warning: " + x).join("\n"); w.hidden = d.warnings.length === 0;
    const tm = { server: d.timing_ms };
    let c = performance.now();
    const lap = (name) => { const n = performance.now(); tm[name] = n - c; c = n; };
    const ready = {};  // per view: from the request's start to the view drawn [ms]
    const done = (name) => { lap(name); ready[name] = performance.now() - t0; };
    modesTable("modes-table", d.modes); modesTable("coupled-modes-table", d.coupled_modes); done("modes");
    table2(d.table2); done("table2");
    margins(d.margins); done("margins");
    pointsTable(d.drawing);
    $("drawing-sub").textContent = `${d.drawing.hull}; lengths in ${d.drawing.unit}; body axes from the CG`;
    const notes = $("drawing-notes"); notes.replaceChildren(...d.drawing.notes.map((n) => el("li", { text: n })));
    fillResponseControls(d.response);
    // a plot off screen is drawn when it comes into view (its data kept), not on every knob move
    const plots = [["drawing", "drawing", () => drawingPlot(d.drawing)], ["roots", "splane", () => splane(d.roots)],
      ["response", "response", () => response(d.response)]];
    let first = true;
    for (const [name, id, draw] of plots) {
      if (!onScreen[id]) { deferred[id] = draw; tm[name] = 0; ready[name] = null; continue; }
      delete deferred[id];
      if (!first) { await nextFrame(); c = performance.now(); }  // show what is drawn so far
      draw(); done(name); first = false;
    }
    const total = performance.now() - t0;
    const entry = { request_ms: t1 - t0, render_ms: performance.now() - r0, total_ms: total, client: tm, ready_ms: ready };
    timings.push(entry);
    const server = Object.values(d.timing_ms).reduce((a, b) => a + b, 0);
    $("status").classList.remove("busy");
    const shown = (x) => x === null ? "when scrolled into view" : fmt(x, 3);
    $("status").textContent = `updated in ${fmt(total, 3)} ms (tables after ${fmt(ready.modes, 3)} ms, drawing ${shown(ready.drawing)}, s-plane ${shown(ready.roots)}, response ${shown(ready.response)}): server ${fmt(server, 3)} ms, request ${fmt(t1 - t0, 3)} ms`;
    timingTable(entry, d.timing_ms);
  }
  function timingTable(entry, server) {
    const rows = Object.entries(server).map(([k, x]) => ({ key: "server:" + k, cells: [{ text: "server: " + k }, { text: fmt(x, 3) }] }));
    for (const [k, x] of Object.entries(entry.client)) if (k !== "server") rows.push({ key: "page:" + k, cells: [{ text: "page: " + k }, { text: fmt(x, 3) }] });
    for (const [k, x] of Object.entries(entry.ready_ms)) rows.push({ key: "ready:" + k, cells: [{ text: "shown after: " + k }, { text: x === null ? "off screen" : fmt(x, 3) }] });
    rows.push({ key: "request", cells: [{ text: "request (server and transfer)" }, { text: fmt(entry.request_ms, 3) }] });
    rows.push({ key: "total", cells: [{ text: "total" }, { text: fmt(entry.total_ms, 3) }] });
    table("timing-table", [{ label: "step", text: true }, { label: "time [ms]" }], rows);
  }
  function renderError(d, status) {
    $("status").classList.remove("busy");
    $("status").textContent = `refused (HTTP ${status}): ` + (current ? "the views show the last vehicle that could be analysed"
      : "correct the input, or choose a vehicle");
    const err = d.error || { message: "unknown error", problems: [] };
    if (d.controls && d.vehicle) {
      const sig = d.vehicle.key + "|" + (params.get("units") || (current ? current.units.system : "")) + "|" + d.vehicle.rotors.join(",");
      if (sig !== builtFor) { buildControls(d.controls); builtFor = sig; fillControls(d.controls); }
      if (!current) fillVehicleSelect(d.bundled, { key: d.vehicle.key, label: d.vehicle.label });
    }
    if (!current && !d.vehicle && d.bundled) {  // nothing to show yet: offer the bundled vehicles
      const sel = $("vehicle-select");
      sel.replaceChildren(el("option", { value: "", text: "choose a vehicle" }), ...d.bundled.map((k) => el("option", { value: k, text: k })));
      sel.value = "";
    }
    clearFieldErrors();
    showBanner("error: " + err.message);
    showFieldErrors(err.problems || []);
    $("main").classList.add("stale");
  }
  function fillVehicleSelect(bundled, v) {
    const sel = $("vehicle-select");
    const keys = [...bundled];
    if (!keys.includes(v.key)) keys.push(v.key);
    sel.replaceChildren(...keys.map((k) => el("option", { value: k, text: k === v.key && !bundled.includes(k) ? `${v.label} (file)` : k })));
    sel.value = v.key;
  }
  function fillResponseControls(r) {
    const sel = $("mixing");
    const sig = r.choices.mixings.join(",") + "|" + r.choices.inputs.join(",");
    if (sel.dataset.sig !== sig) {
      const g1 = el("optgroup", { label: "mixings" }), g2 = el("optgroup", { label: "one rotor's control" });
      for (const m of r.choices.mixings) g1.append(el("option", { value: m, text: m.replace(/_/g, " ") }));
      for (const m of r.choices.inputs) g2.append(el("option", { value: m, text: m }));
      sel.replaceChildren(g1, g2); sel.dataset.sig = sig;
    }
    sel.value = r.mixing;
    $("response-model").value = r.model;
  }

  // ---------------------------------------------------------------- page events
  $("units").addEventListener("change", () => setParam("units", $("units").value));
  $("vehicle-select").addEventListener("change", () => {
    const key = $("vehicle-select").value;
    for (const k of [...params.keys()]) if (k !== "units") params.delete(k);
    setParam("vehicle", key);
  });
  $("reset-all").addEventListener("click", () => {
    for (const k of [...params.keys()]) if (!["vehicle", "units", "mixing", "amplitude", "duration", "model"].includes(k)) params.delete(k);
    schedule();
  });
  $("mixing").addEventListener("change", () => setParam("mixing", $("mixing").value));
  $("response-model").addEventListener("change", () => setParam("model", $("response-model").value === "paper" ? null : $("response-model").value));
  for (const [id, key, def] of [["amplitude", "amplitude", "1 deg"], ["duration", "duration", "300 s"]]) {
    const input = $(id);
    if (params.get(key)) input.value = params.get(key);
    input.addEventListener("change", () => setParam(key, input.value.trim() === def ? null : input.value.trim()));
    input.addEventListener("keydown", (ev) => { if (ev.key === "Enter") input.dispatchEvent(new Event("change")); });
  }
  $("vehicle-file").addEventListener("change", async () => {
    const f = $("vehicle-file").files[0];
    const list = $("file-errors"); list.replaceChildren();
    if (!f) return;
    let res, data;
    try {
      res = await fetch("/api/vehicles", { method: "POST", body: f, headers: { "X-Filename": encodeURIComponent(f.name), "Content-Type": "application/toml" } });
      data = await res.json();
    } catch (err) { list.append(el("li", { text: "upload failed: " + err })); return; }
    if (!res.ok) {
      const e = data.error || { message: "refused", problems: [] };
      list.append(el("li", { text: e.message }));
      return;
    }
    for (const k of [...params.keys()]) if (k !== "units") params.delete(k);
    $("vehicle-file").value = "";
    setParam("vehicle", data.key);
  });
  $("download").addEventListener("click", (ev) => {  // a refused state has no vehicle file
    if (document.body.dataset.state === "error") {
      ev.preventDefault();
      $("status").textContent = "nothing to download: the current input is refused (see the message above)";
    }
  });
  $("copy-link").addEventListener("click", async () => {
    try { await navigator.clipboard.writeText(location.href); $("status").textContent = "link copied: " + location.href; }
    catch (err) { $("status").textContent = "copy this address: " + location.href; }
  });

  function start() {
    if (typeof Plotly === "undefined") { showBanner("plotly.js did not load"); return; }
    $("download").href = "/api/download?" + query();
    update();
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start); else start();
})();
