// The readylog replay viewer. It reads the recording and the style embedded above as JSON,
// then draws the frame at the current time on the canvas and fills the side panel, the log
// and the header. What the DOM exposes to tests is listed in docs/replay.md.
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const rec = JSON.parse($("recording").textContent);
  const style = JSON.parse($("style").textContent);
  const scene = rec.scene;
  const frames = rec.frames;
  const log = rec.log.slice().sort((a, b) => a.time - b.time);
  const teams = new Map(style.teams);
  const TRAIL_SECONDS = 5;
  const MARGIN = 16;
  const JUMP_METRES = 1.5;
  const canvas = $("view");
  const ctx = canvas.getContext("2d");
  const first = frames.length ? frames[0].time : 0;
  const last = frames.length ? frames[frames.length - 1].time : 0;
  let now = first;
  let playing = false;
  let speed = 1;
  let clock = null; // the animation timestamp of the previous tick, while playing
  let logShown = 0;
  let fit = null;

  // The number of items of `list` whose time is at or before `t` (list sorted by time).
  function countUpTo(list, t) {
    let lo = 0, hi = list.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (list[mid].time <= t) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  // World metres (y up) to canvas pixels (y down), the scene centred with a margin.
  function makeFit(w, h) {
    let s = Math.min((w - 2 * MARGIN) / scene.width, (h - 2 * MARGIN) / scene.height);
    if (!(s > 0 && isFinite(s))) s = 1;
    const left = (w - scene.width * s) / 2, top = (h - scene.height * s) / 2;
    return { s, p: (x, y) => [left + x * s, top + (scene.height - y) * s] };
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth || 800, h = canvas.clientHeight || 600;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    fit = makeFit(w, h);
  }

  function colourOf(b) {
    switch (b.kind) {
      case "ball": return style.ball;
      case "person": return style.person;
      case "parcel": return style.parcel;
      default: return teams.get(b.team) || style.robot;
    }
  }

  function polyline(points, close) {
    ctx.beginPath();
    points.forEach(([x, y], i) => {
      const [px, py] = fit.p(x, y);
      if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    });
    if (close) ctx.closePath();
  }

  function drawScene() {
    ctx.fillStyle = style.background;
    const [x0, y0] = fit.p(0, scene.height);
    ctx.fillRect(x0, y0, scene.width * fit.s, scene.height * fit.s);
    ctx.strokeStyle = style.floor_line;
    ctx.lineWidth = 2;
    scene.lines.forEach((l) => { polyline(l, false); ctx.stroke(); });
    ctx.fillStyle = style.wall;
    scene.walls.forEach((w) => { polyline(w, true); ctx.fill(); });
    ctx.fillStyle = style.label;
    ctx.strokeStyle = style.background; // a halo keeps a label readable over furniture
    ctx.lineWidth = 3;
    ctx.font = "12px sans-serif";
    ctx.textAlign = "center";
    scene.labels.forEach((l) => {
      const [x, y] = fit.p(l.at[0], l.at[1]);
      ctx.strokeText(l.text, x, y);
      ctx.fillText(l.text, x, y);
    });
  }

  function drawDoors(frame) {
    (frame.doors || []).forEach((d) => {
      ctx.strokeStyle = d.open ? style.door_open : style.door_closed;
      ctx.lineWidth = d.open ? 2 : 5;
      ctx.setLineDash(d.open ? [4, 3] : []);
      polyline([d.a, d.b], false);
      ctx.stroke();
    });
    ctx.setLineDash([]);
  }

  // Each moving body's positions over the last TRAIL_SECONDS up to frame index `i`.
  function drawTrails(i) {
    const trails = new Map();
    for (let j = i; j >= 0 && frames[j].time >= frames[i].time - TRAIL_SECONDS; j--) {
      frames[j].bodies.forEach((b) => {
        if (b.kind === "parcel") return;
        if (!trails.has(b.name)) trails.set(b.name, { colour: colourOf(b), points: [] });
        trails.get(b.name).points.push([b.x, b.y]);
      });
    }
    ctx.globalAlpha = 0.45;
    ctx.lineWidth = 2;
    trails.forEach((t) => { ctx.strokeStyle = t.colour; polyline(t.points, false); ctx.stroke(); });
    ctx.globalAlpha = 1;
  }

  function drawPaths(frame) {
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    frame.bodies.forEach((b) => {
      if (!b.path || !b.path.length) return;
      ctx.strokeStyle = colourOf(b);
      polyline([[b.x, b.y]].concat(b.path), false);
      ctx.stroke();
    });
    ctx.setLineDash([]);
  }

  function drawBody(b) {
    const [x, y] = fit.p(b.x, b.y);
    const r = Math.max(b.radius * fit.s, 2);
    ctx.fillStyle = colourOf(b);
    ctx.strokeStyle = "#222";
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    if (b.kind === "parcel") {
      ctx.save();
      ctx.translate(x, y);
      ctx.rotate(-b.theta);
      ctx.rect(-r, -r, 2 * r, 2 * r);
      ctx.restore();
    } else {
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
    ctx.globalAlpha = b.kind === "scripted" ? 0.75 : 1;
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.setLineDash(b.kind === "scripted" ? [3, 2] : []);
    ctx.stroke();
    ctx.setLineDash([]);
    if (b.kind !== "robot" && b.kind !== "scripted") return;
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + r * Math.cos(b.theta), y - r * Math.sin(b.theta));
    ctx.stroke();
    ctx.fillStyle = "#111";
    ctx.font = "11px sans-serif";
    ctx.textAlign = "center";
    ctx.fillText(b.name, x, y - r - 3);
  }

  // The robots' names in order of first appearance, one row each in the side panel.
  function buildPanel() {
    const body = document.querySelector("#robots tbody");
    const seen = new Set();
    frames.forEach((f) => f.bodies.forEach((b) => {
      if ((b.kind !== "robot" && b.kind !== "scripted") || seen.has(b.name)) return;
      seen.add(b.name);
      const row = document.createElement("tr");
      row.dataset.robot = b.name;
      const name = document.createElement("td");
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = colourOf(b);
      name.append(swatch, b.name);
      row.append(name);
      ["action", "program"].forEach((c) => {
        const cell = document.createElement("td");
        cell.className = c;
        row.append(cell);
      });
      body.append(row);
    }));
  }

  function updatePanel(frame) {
    const byName = new Map(frame ? frame.bodies.map((b) => [b.name, b]) : []);
    document.querySelectorAll("#robots tbody tr").forEach((row) => {
      const b = byName.get(row.dataset.robot);
      row.querySelector(".action").textContent = b ? (b.action || (b.kind === "scripted" ? "scripted" : "idle")) : "";
      row.querySelector(".program").textContent = b ? (b.program || "") : "";
    });
  }

  // Shows exactly the log lines at or before the current time, newest at the bottom.
  function updateLog() {
    const box = $("log");
    const want = countUpTo(log, now);
    while (logShown > want) { box.lastChild.remove(); logShown--; }
    while (logShown < want) {
      const l = log[logShown++];
      const line = document.createElement("div");
      line.className = "log-line";
      line.dataset.time = l.time;
      const t = document.createElement("span");
      t.className = "t";
      t.textContent = l.time.toFixed(1) + " ";
      const who = document.createElement("span");
      who.className = "who";
      who.textContent = l.robot ? l.robot + " " : "";
      line.append(t, who, l.text);
      line.addEventListener("click", () => seek(l.time));
      box.append(line);
    }
    box.scrollTop = box.scrollHeight;
    document.body.dataset.logShown = logShown;
  }

  // The bodies of frame `i` moved on towards frame `i + 1` in proportion to the time between
  // them, so playback is smooth at any frame rate; a body that jumps (a ball put back on
  // the spot) is not moved.
  function between(i) {
    const a = frames[i], b = frames[i + 1];
    if (!b || b.time <= a.time || now <= a.time) return a.bodies;
    const k = (now - a.time) / (b.time - a.time);
    const next = new Map(b.bodies.map((q) => [q.name, q]));
    return a.bodies.map((p) => {
      const q = next.get(p.name);
      if (!q || Math.hypot(q.x - p.x, q.y - p.y) > JUMP_METRES) return p;
      let turn = q.theta - p.theta;
      turn -= 2 * Math.PI * Math.round(turn / (2 * Math.PI));
      return Object.assign({}, p, {
        x: p.x + k * (q.x - p.x), y: p.y + k * (q.y - p.y), theta: p.theta + k * turn,
      });
    });
  }

  function render() {
    const i = countUpTo(frames, now) - 1;
    const frame = i >= 0 ? frames[i] : null;
    const w = canvas.clientWidth || 800, h = canvas.clientHeight || 600;
    ctx.clearRect(0, 0, w, h);
    drawScene();
    if (frame) {
      drawDoors(frame);
      drawTrails(i);
      drawPaths(frame);
      between(i).forEach(drawBody);
    }
    $("time").textContent = "t = " + now.toFixed(1) + " s";
    const score = frame && frame.score;
    $("score").textContent = score ? score[0] + " : " + score[1] : "";
    $("frame-index").textContent = i + 1;
    $("slider").value = now;
    $("play").textContent = playing ? "pause" : "play";
    document.body.dataset.frame = i;
    document.body.dataset.time = now;
    updatePanel(frame);
    updateLog();
  }

  function seek(t) {
    now = Math.min(Math.max(t, first), last);
    render();
  }

  function step(by) {
    const i = Math.min(Math.max(countUpTo(frames, now) - 1 + by, 0), frames.length - 1);
    if (i >= 0) seek(frames[i].time);
  }

  function togglePlay() {
    playing = !playing;
    if (playing && now >= last) now = first;
    clock = null;
    render();
    if (playing) requestAnimationFrame(tick);
  }

  function tick(ts) {
    if (!playing) return;
    if (clock !== null) now += ((ts - clock) / 1000) * speed;
    clock = ts;
    if (now >= last) { now = last; playing = false; }
    render();
    if (playing) requestAnimationFrame(tick);
  }

  function onKey(e) {
    const field = e.target.tagName === "SELECT" || e.target.tagName === "INPUT";
    if (field && e.key !== " ") return;
    const keys = {
      " ": togglePlay,
      ArrowLeft: () => step(-1),
      ArrowRight: () => step(1),
      Home: () => seek(first),
      End: () => seek(last),
    };
    const act = keys[e.key];
    if (!act) return;
    e.preventDefault();
    act();
  }

  // `#end` starts at the last frame, `#t=12.5` at that time.
  function startTime() {
    const hash = window.location.hash;
    if (hash === "#end") return last;
    const m = /^#t=([0-9.]+)$/.exec(hash);
    return m ? Number(m[1]) : first;
  }

  const slider = $("slider");
  slider.min = first;
  slider.max = last;
  slider.addEventListener("input", () => seek(Number(slider.value)));
  $("speed").addEventListener("change", (e) => { speed = Number(e.target.value); });
  $("play").addEventListener("click", (e) => { togglePlay(); e.target.blur(); });
  document.addEventListener("keydown", onKey);
  window.addEventListener("resize", () => { resize(); render(); });
  $("frame-count").textContent = frames.length;
  document.body.dataset.frames = frames.length;
  document.body.dataset.logLines = log.length;
  buildPanel();
  resize();
  seek(startTime());
  document.body.dataset.ready = "1";
})();
