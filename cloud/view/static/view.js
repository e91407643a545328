// SMDT live view: draws the cloud's `net` and `frame` server-sent events (cloud/view/stream.py)
// on one canvas. Drag to pan, wheel to zoom, double-click to fit. Plain script, no build step.
"use strict";
(function () {
  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const $ = (id) => document.getElementById(id);
  const token = new URLSearchParams(location.search).get("token") || "";
  const CLASS_COLOURS = ["#9e9e9e", "#1e88e5", "#5e35b1", "#3949ab", "#6d4c41", "#00897b",
    "#43a047", "#e53935", "#8d6e63", "#f4511e", "#bdbdbd", "#bdbdbd"];
  const PEDESTRIAN = 7, BICYCLE = 6;
  const HEALTH = { ok: "#43a047", degraded: "#fb8c00", down: "#e53935", silent: "#e53935",
    unknown: "#9e9e9e" };
  const STALE_MS = 12000;
  const CHUNK = 100;  // objects per path when drawing  // no event (frames or keep-alives) this long: reconnect

  // what the page shows, for people and for tests (window.__smdt)
  const state = {
    connected: false, connects: 0, frames: 0, net: null, frame: null, errors: [],
    drawn: { objects: 0, ids: [], sx: [], sy: [], events: [], routes: {}, links: 0 },
    drawMs: 0, view: { cx: 0, cy: 0, scale: 1 },
    toScreen: (x, y) => toScreen(x, y),
    redraw: () => { draw(); return state.drawMs; },  // `smdt bench view` times this
  };
  window.__smdt = state;

  let linkPaths = [], linkMid = [], dirty = true, lastEvent = 0, source = null, panelAt = 0;

  function toScreen(x, y) {
    const v = state.view;
    return [(x - v.cx) * v.scale + canvas.width / 2, canvas.height / 2 - (y - v.cy) * v.scale];
  }
  function toWorld(px, py) {
    const v = state.view;
    return [(px - canvas.width / 2) / v.scale + v.cx, (canvas.height / 2 - py) / v.scale + v.cy];
  }
  function fit() {
    if (!state.net) return;
    const [x0, y0, x1, y1] = state.net.bounds;
    const w = Math.max(x1 - x0, 10), h = Math.max(y1 - y0, 10);
    state.view = { cx: (x0 + x1) / 2, cy: (y0 + y1) / 2,
      scale: 0.9 * Math.min(canvas.width / w, canvas.height / h) };
    dirty = true;
  }
  function resize() {
    canvas.width = canvas.clientWidth; canvas.height = canvas.clientHeight;
    dirty = true;
  }

  // ---- stream ----------------------------------------------------------------------------
  function connect() {
    if (source) source.close();
    setStatus("connecting");
    source = new EventSource("/view/stream?token=" + encodeURIComponent(token));
    source.onopen = () => { state.connected = true; state.connects += 1; lastEvent = Date.now();
      setStatus("live"); };
    source.onmessage = () => { lastEvent = Date.now(); };
    source.addEventListener("net", (e) => { lastEvent = Date.now(); onNet(JSON.parse(e.data)); });
    source.addEventListener("frame", (e) => {
      lastEvent = Date.now(); state.frame = JSON.parse(e.data); state.frames += 1; dirty = true;
    });
    source.onerror = () => {
      state.connected = false; setStatus("reconnecting");
      if (source.readyState === EventSource.CLOSED) setTimeout(connect, 1000);
    };
  }
  setInterval(() => {  // a half-open connection sends nothing: start over
    if (state.connected && Date.now() - lastEvent > STALE_MS) { state.connected = false; connect(); }
  }, 2000);

  function onNet(net) {
    const first = !state.net;
    state.net = net;
    $("site").textContent = net.site;
    linkPaths = net.links.shapes.map((s) => {
      const p = new Path2D();
      for (let k = 0; k < s.length; k += 2) (k ? p.lineTo : p.moveTo).call(p, s[k], s[k + 1]);
      return p;
    });
    linkMid = net.links.shapes.map((s) => {
      const k = 2 * Math.floor(s.length / 4);
      return [s[k], s[k + 1]];
    });
    if (first) fit();
    dirty = true;
  }
  function setStatus(text) {
    const el = $("status"); el.textContent = text; el.className = text;
  }

  // ---- drawing ---------------------------------------------------------------------------
  function ratioColour(r) {
    if (r >= 1e5) return "#6a1b9a";  // blocked
    if (r < 1.25) return "#43a047";
    if (r < 2) return "#c0ca33";
    if (r < 4) return "#fb8c00";
    return "#e53935";
  }
  function worldTransform() {
    const v = state.view;
    ctx.setTransform(v.scale, 0, 0, -v.scale, canvas.width / 2 - v.cx * v.scale,
      canvas.height / 2 + v.cy * v.scale);
  }
  function strokeLinks(indices, colour, px, dash) {
    if (!indices.length) return;
    ctx.strokeStyle = colour; ctx.lineWidth = px / state.view.scale;
    ctx.setLineDash(dash ? dash.map((d) => d / state.view.scale) : []);
    for (let j = 0; j < indices.length; j += CHUNK) {
      const path = new Path2D();
      for (const i of indices.slice(j, j + CHUNK)) if (linkPaths[i]) path.addPath(linkPaths[i]);
      ctx.stroke(path);
    }
  }

  function draw() {
    const t0 = performance.now();
    const net = state.net, f = state.frame, v = state.view;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#fafafa"; ctx.fillRect(0, 0, canvas.width, canvas.height);
    const drawn = { objects: 0, ids: [], sx: [], sy: [], events: [], routes: {}, links: 0 };
    if (!net) { state.drawn = drawn; return; }
    worldTransform();
    // links: grey dashed when unobserved, else coloured by t_jry / t_free
    const buckets = new Map(), seen = new Uint8Array(linkPaths.length);
    if (f) {
      f.links.i.forEach((i, k) => {
        // a blocked link (an event) is drawn as such even where no sensor sees it
        if (!f.links.observed[k] && f.links.ratio[k] < 1e5) return;
        seen[i] = 1;
        const c = ratioColour(f.links.ratio[k]);
        if (!buckets.has(c)) buckets.set(c, []);
        buckets.get(c).push(i);
      });
    }
    const unobserved = [];
    for (let i = 0; i < linkPaths.length; i++) if (!seen[i]) unobserved.push(i);
    strokeLinks(unobserved, "#b0b0b0", 2, [6, 4]);
    for (const [c, idx] of buckets) strokeLinks(idx, c, 4);
    drawn.links = linkPaths.length;
    ctx.setLineDash([]);
    // RSUs: range circle coloured by health
    const rsuHealth = {};
    if (f) for (const r of f.rsus) rsuHealth[r.id] = r.status;
    for (const r of net.rsus) {
      const c = HEALTH[rsuHealth[r.id] || "unknown"] || HEALTH.unknown;
      ctx.beginPath(); ctx.arc(r.x, r.y, r.range_m, 0, 2 * Math.PI);
      ctx.fillStyle = c + "18"; ctx.fill();
      ctx.strokeStyle = c; ctx.lineWidth = 1.5 / v.scale; ctx.stroke();
    }
    if (f) {
      // routes under the vehicles
      for (const c of f.cavs) {
        strokeLinks(c.route, "rgba(0, 172, 193, 0.55)", 9);
        drawn.routes[c.id] = c.route.slice();
      }
      // SUMO's ground truth (simulation), faded
      if (f.truth) {  // 7 px faded squares: where nothing of the DT sits on one, it misses
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.fillStyle = "rgba(90, 90, 90, 0.3)";
        for (let j = 0; j < f.truth.x.length; j += CHUNK) {
          const p = new Path2D();
          for (let k = j; k < Math.min(j + CHUNK, f.truth.x.length); k++) {
            const [sx, sy] = toScreen(f.truth.x[k], f.truth.y[k]);
            p.rect(sx - 3.5, sy - 3.5, 7, 7);
          }
          ctx.fill(p);
        }
        worldTransform();
      }
      drawObjects(f.objects, drawn);
      drawCavs(f.cavs);
      drawEvents(f.events, drawn);
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    state.drawn = drawn;
    state.drawMs = performance.now() - t0;
  }

  function drawObjects(o, drawn) {
    // in screen space, one path per class: a box turned to the heading when it is big enough
    // to see, else a 3 px square; people as squares (no arcs: thousands stay cheap)
    const v = state.view, n = o.id.length, paths = new Map();
    const k0 = v.scale, ox = canvas.width / 2 - v.cx * k0, oy = canvas.height / 2 + v.cy * k0;
    const big = 2.25 * k0 >= 4;
    const ids = new Array(n), sxs = new Array(n), sys = new Array(n);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    for (let k = 0; k < n; k++) {
      const lab = o.label[k], sx = o.x[k] * k0 + ox, sy = oy - o.y[k] * k0;
      ids[k] = o.id[k]; sxs[k] = sx; sys[k] = sy;
      // paths of at most CHUNK objects: one path of thousands rasterizes ~8 times slower
      let list = paths.get(lab);
      if (!list) { list = [[new Path2D(), 0]]; paths.set(lab, list); }
      let last = list[list.length - 1];
      if (last[1] >= CHUNK) { last = [new Path2D(), 0]; list.push(last); }
      last[1] += 1;
      const p = last[0];
      if (!big) { p.rect(sx - 1.5, sy - 1.5, 3, 3); continue; }
      if (lab === PEDESTRIAN || lab === BICYCLE) {
        const r = Math.max(0.4 * k0, 2);
        p.rect(sx - r, sy - r, 2 * r, 2 * r);
        continue;
      }
      const hl = 2.25 * k0, hw = 0.9 * k0, c = Math.cos(o.yaw[k]), s = -Math.sin(o.yaw[k]);
      p.moveTo(sx + c * hl - s * hw, sy + s * hl + c * hw);
      p.lineTo(sx - c * hl - s * hw, sy - s * hl + c * hw);
      p.lineTo(sx - c * hl + s * hw, sy - s * hl - c * hw);
      p.lineTo(sx + c * hl + s * hw, sy + s * hl - c * hw);
      p.closePath();
    }
    for (const [lab, list] of paths) {
      ctx.fillStyle = CLASS_COLOURS[lab] || "#9e9e9e";
      for (const [p] of list) ctx.fill(p);
    }
    drawn.ids = ids; drawn.sx = sxs; drawn.sy = sys; drawn.objects = n;
    // ids and speeds only when there is room to read them
    if (v.scale > 4 && n <= 400) {
      ctx.font = "11px sans-serif"; ctx.fillStyle = "#212121";
      for (let k = 0; k < n; k++) {
        const sx = sxs[k], sy = sys[k];
        if (sx < 0 || sy < 0 || sx > canvas.width || sy > canvas.height) continue;
        ctx.fillText(`#${o.id[k]} ${(o.speed[k] * 3.6).toFixed(0)} km/h`, sx + 6, sy - 6);
      }
    }
    worldTransform();
  }

  function drawCavs(cavs) {
    const v = state.view, size = Math.max(3, 10 / v.scale);
    for (const c of cavs) {
      const co = Math.cos(c.yaw), s = Math.sin(c.yaw);
      ctx.beginPath();
      ctx.moveTo(c.x + co * size, c.y + s * size);
      ctx.lineTo(c.x - co * size * 0.6 - s * size * 0.6, c.y - s * size * 0.6 + co * size * 0.6);
      ctx.lineTo(c.x - co * size * 0.6 + s * size * 0.6, c.y - s * size * 0.6 - co * size * 0.6);
      ctx.closePath();
      ctx.fillStyle = c.mode === "standalone" ? "#fb8c00" : "#00acc1"; ctx.fill();
      ctx.strokeStyle = "#004d56"; ctx.lineWidth = 1 / v.scale; ctx.stroke();
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.font = "bold 12px sans-serif"; ctx.fillStyle = "#004d56";
    for (const c of cavs) {
      const [sx, sy] = toScreen(c.x, c.y);
      ctx.fillText(`${c.id} · ${c.radio || c.mode}`, sx + 10, sy + 14);
    }
    worldTransform();
  }

  function drawEvents(events, drawn) {
    const v = state.view;
    for (const e of events) {
      ctx.beginPath(); ctx.arc(e.x, e.y, Math.max(4, 14 / v.scale), 0, 2 * Math.PI);
      ctx.strokeStyle = "#d50000"; ctx.lineWidth = 3 / v.scale; ctx.stroke();
      drawn.events.push(e.id);
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.font = "bold 12px sans-serif"; ctx.fillStyle = "#d50000";
    for (const e of events) {
      const [sx, sy] = toScreen(e.x, e.y);
      ctx.fillText(e.kind.replace("_", " "), sx + 16, sy - 10);
    }
    worldTransform();
  }

  // ---- side panel (DOM: a few rows, refreshed at most 4 times a second) ----------------
  function rows(el, items) {
    el.replaceChildren(...items.map((cells) => {
      const tr = document.createElement(el.tagName === "TABLE" ? "tr" : "li");
      if (el.tagName === "TABLE") {
        for (const c of cells) {
          const td = document.createElement("td"); td.textContent = c; tr.appendChild(td);
        }
      } else tr.textContent = cells;
      return tr;
    }));
  }
  const fmt = (x) => (x === null || x === undefined ? "–" : Number(x).toFixed(1));
  function panel() {
    const f = state.frame;
    if (!f) { $("counts").textContent = "no frame yet"; return; }
    $("counts").textContent = `${f.objects.id.length} objects · ${f.cavs.length} CAVs · ` +
      `${f.events.length} events · frame ${f.seq}`;
    rows($("events"), f.events.map((e) => `${e.kind} at ${e.where} ${e.element} · ` +
      `${fmt(e.age_s)} s · seen by ${e.evidence.join(", ") || "operator"}`));
    rows($("cavs"), f.cavs.map((c) => `${c.id} ${(c.speed * 3.6).toFixed(0)} km/h · ` +
      `${c.mode}${c.radio ? " over " + c.radio : ""} · ` +
      `${c.route_id ? c.route_id + " v" + c.version : "no route"}`));
    rows($("rsus"), f.rsus.map((r) => `${r.id} ${r.status} · T_RSU ${fmt(r.t_rsu_ms)} ms · ` +
      `heard ${r.age_s === null ? "never" : fmt(r.age_s) + " s ago"}`));
    rows($("latency"), [["term", "last", "max", "mean", "n"],
      ...Object.entries(f.latency).map(([t, v]) =>
        [t, fmt(v.last_ms), fmt(v.max_ms), fmt(v.mean_ms), String(v.count)])]);
    rows($("pdr"), [["stream", "source", "PDR", "missing"],
      ...f.pdr.map((s) => [s.topic, s.source, (100 * s.pdr).toFixed(1) + " %",
        String(s.missing)])]);
  }

  function tick() {
    if (dirty) {
      dirty = false;
      draw();
      if (performance.now() - panelAt > 250) { panelAt = performance.now(); panel(); }
    }
    requestAnimationFrame(tick);
  }

  // ---- pan and zoom ----------------------------------------------------------------------
  let drag = null;
  canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { drag = null; });
  window.addEventListener("mousemove", (e) => {
    if (!drag) return;
    state.view.cx -= (e.clientX - drag[0]) / state.view.scale;
    state.view.cy += (e.clientY - drag[1]) / state.view.scale;
    drag = [e.clientX, e.clientY]; dirty = true;
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const [wx, wy] = toWorld(e.offsetX, e.offsetY);
    const k = Math.exp(-e.deltaY * 0.0015);
    state.view.scale = Math.min(Math.max(state.view.scale * k, 1e-3), 200);
    const [nx, ny] = toWorld(e.offsetX, e.offsetY);
    state.view.cx += wx - nx; state.view.cy += wy - ny; dirty = true;
  }, { passive: false });
  canvas.addEventListener("dblclick", fit);
  window.addEventListener("resize", resize);
  window.addEventListener("error", (e) => state.errors.push(String(e.message)));

  resize();
  connect();
  requestAnimationFrame(tick);
})();
