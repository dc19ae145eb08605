// The editor page: its state, renders, the source pane (gutter, highlighted lines,
// diagnostics), the selection and property panel, menus, keys and the file. The mouse on the
// image is in image_tools.js, camera geometry in view_math.js, text edits in source_model.js.
// The server evaluates and renders; the page only edits text and asks for pictures.
"use strict";

const M = SourceModel;
const $ = (id) => document.getElementById(id);
const textarea = $("source"), img = $("render");

const state = {
  file: "",
  saved: "",            // the text as last loaded or saved
  view: null,           // a named view to apply on the next render
  camera: null,         // the camera of the last render (kept so edits do not move the view)
  projection: "perspective",
  shading: "phong",
  axes: false,          // View > Axes
  frame: null,          // the last render's answer
  selection: null,      // the selected statement's start index in the text
  renders: 0,           // completed renders (tests wait on it)
  picking: 0,           // questions to the server about what is under the mouse
  widths: [],           // of the images shown, in order (tests: drags render half size)
  busy: false,
  pending: false,
  undo: [],
  redo: [],
  lastText: "",         // the text before the latest typing (the undo step typing makes)
  typing: false,        // inside a burst of typing
};

const cameraText = (c) => [...c.eye, ...c.center, ...c.up].map((x) => M.format(x)).join(",");

// ---- rendering ----
function renderRequest() {
  // While the mouse drags (a move, a turn, an orbit, the wheel) half the pixels, a quarter of
  // the work; the full image follows when it stops. The image is shown at the pane's size.
  const size = viewportSize();
  const pixels = state.interactive ? size.map((x) => Math.max(32, Math.round(x / 2))) : size;
  const req = { source: textarea.value, imgsize: pixels.join(","), projection: state.projection, shading: state.shading,
                axes: state.axes };
  state.displaySize = size;
  if (state.view) req.view = state.view;
  else if (state.camera) req.camera = cameraText(state.camera);
  if (state.selection != null && state.selection < textarea.value.length)
    req.highlight = M.lineColumnOf(textarea.value, state.selection);
  return req;
}

function viewportSize() {
  const vp = $("viewport");
  const w = Math.max(64, Math.min(1600, Math.floor(vp.clientWidth))), h = Math.max(64, Math.min(1200, Math.floor(vp.clientHeight)));
  return [w, h];
}

// Asks for a render of the current text and view; while one is running, the next waits
// (only the newest text is rendered). When the text changed, the running render is cancelled:
// its picture of the old text is not wanted any more (a drag lets it finish, to show motion).
function requestRender() {
  if (state.busy) {
    if (!state.pending && textarea.value !== state.runningSource) post("/api/cancel", {}).catch(() => {});
    state.pending = true;
    return;
  }
  state.busy = true;
  img.classList.add("busy");
  const req = renderRequest();
  state.runningSource = req.source;
  state.view = null;
  const display = state.displaySize;
  post("/api/render", req)
    .then((frame) => showFrame(Object.assign(frame, { display }), req.source))
    .catch((e) => setStatus("render failed: " + e.message))
    .finally(() => {
      state.busy = false;
      img.classList.remove("busy");
      if (state.pending) {
        state.pending = false;
        requestRender();
      } else {
        state.renders++;
      }
    });
}

function showFrame(frame, source) {
  if (frame.ok === undefined) throw new Error(frame.error || "bad answer");
  if (frame.cancelled) return;  // a newer render follows
  showDiagnostics(frame.diagnostics || [], source, frame.echo || []);
  if (!frame.ok) {
    img.classList.add("stale");
    setStatus("error: the image shows the last good version");
    return;
  }
  state.frame = frame;
  state.frame.source = source;
  state.widths.push(frame.width);
  state.camera = frame.camera;
  // A camera() statement that changed in the text wins over the view kept on screen.
  const sceneCamera = JSON.stringify(frame.scene_camera || null);
  const cameraEdited = state.sceneCamera !== undefined && sceneCamera !== state.sceneCamera && frame.scene_camera;
  state.sceneCamera = sceneCamera;
  if (cameraEdited) {  // render again from the scene's camera
    state.camera = null;
    state.view = null;
    requestRender();
  }
  img.classList.remove("stale");
  state.loading = true;
  img.src = frame.image;
  const [w, h] = frame.display || [frame.width, frame.height];
  img.style.width = w + "px";
  img.style.height = h + "px";
  const warnings = frame.diagnostics.filter((d) => d.severity === "warning").length;
  setStatus(`rendered in ${Math.round(frame.eval_ms + frame.render_ms)} ms` + (warnings ? ` · ${warnings} warning(s)` : "") +
            (state.part && state.part.note && state.part.start === state.selection ? " · " + state.part.note : ""));
  updateMenuChecks();
  updateSelectMenu();
  showSelection();
}

// The statements of the last good frame with their start index in the current text (the
// frame's text may differ while the user types: then only lines are compared).
function statementsNow() {
  const f = state.frame;
  if (!f) return [];
  return f.statements.filter((s) => s.in_main).map((s) => ({ ...s, start: M.indexOf(f.source, s.line, s.column) }));
}

function selectedStatement() {
  if (state.selection == null || !state.frame || state.frame.source !== textarea.value) return null;
  return statementsNow().find((s) => s.start === state.selection) || null;
}

// ---- source pane: gutter, bands for the selection and for diagnostics ----
let diagnosticLines = [];

function refreshGutter() {
  const lines = textarea.value.split("\n").length;
  const g = $("gutter");
  if (g.childElementCount !== lines) {
    g.innerHTML = "";
    for (let i = 1; i <= lines; i++) {
      const d = document.createElement("div");
      d.textContent = i;
      g.appendChild(d);
    }
  }
  for (const d of g.children) d.className = "";
  for (const { line, severity, message } of diagnosticLines) {
    const d = g.children[line - 1];
    if (d) {
      d.className = severity === "error" ? "err" : "warn";
      d.title = message;
    }
  }
  refreshBands();
}

function refreshBands() {
  const bands = $("bands");
  bands.innerHTML = "";
  bands.style.transform = `translateY(${-textarea.scrollTop}px)`;
  $("gutter").scrollTop = textarea.scrollTop;
  const band = (line, cls, message) => {
    const d = document.createElement("div");
    d.className = cls;
    d.dataset.line = line;
    d.style.top = (line - 1) * 18 + "px";
    // The message at its line, at the right edge (behind the text, which stays readable).
    if (message) d.textContent = message;
    bands.appendChild(d);
  };
  for (const { line, severity, message } of diagnosticLines) band(line, severity === "error" ? "err" : "warn", message);
  if (state.selection != null && state.selection <= textarea.value.length) {
    const end = M.statementEnd(textarea.value, state.selection);
    const a = M.lineOf(textarea.value, state.selection), b = M.lineOf(textarea.value, Math.max(state.selection, end - 1));
    for (let l = a; l <= b; l++) band(l, "sel");
  }
}

function showDiagnostics(list, source, echo) {
  const ul = $("diagnostics");
  ul.innerHTML = "";
  diagnosticLines = [];
  for (const line of echo || []) {
    const li = document.createElement("li");
    li.className = "echo";
    li.textContent = line;
    ul.appendChild(li);
  }
  for (const d of list) {
    const li = document.createElement("li");
    li.className = d.severity;
    const where = d.file ? `${d.file}:${d.line}:${d.column}: ` : "";
    li.textContent = `${where}${d.severity}: ${d.message}` + (d.notes || []).map((n) => `\n  note: ${n.message}` + (n.file ? ` at ${n.file}:${n.line}:${n.column}` : "")).join("");
    if (d.in_main && d.line > 0) {
      diagnosticLines.push({ line: d.line, severity: d.severity, message: d.message });
      li.dataset.line = d.line;
      li.addEventListener("click", () => jumpTo(M.indexOf(source, d.line, d.column)));
    }
    ul.appendChild(li);
  }
  refreshGutter();
}

function jumpTo(index) {
  textarea.focus();
  textarea.setSelectionRange(index, index);
  scrollToLine(M.lineOf(textarea.value, index));
}

function scrollToLine(line) {
  const top = (line - 1) * 18, h = textarea.clientHeight;
  if (top < textarea.scrollTop || top > textarea.scrollTop + h - 36) textarea.scrollTop = Math.max(0, top - h / 3);
  refreshBands();
}

// ---- selection ----
// start: a statement's first index in the text (a top-level one, or one inside a block);
// part: {start, bounds} of a primitive picked inside it (a double click), for its box.
function select(start, part) {
  const changed = state.selection !== start;
  state.selection = start;
  state.part = part || null;
  showSelection();
  if (changed && state.frame) requestRender();  // the tint moves (the scene is not evaluated again)
  if (start != null) scrollToLine(M.lineOf(textarea.value, start));
}

function showSelection() {
  refreshBands();
  showProperties();
  const box = $("selection-box"), s = selectedStatement();
  const part = state.part && state.part.start === state.selection ? state.part : null;
  const bounds = part ? part.bounds : s && s.bounds;
  if (!bounds || !state.frame) {
    box.hidden = true;
    return;
  }
  drawBox(bounds, [0, 0, 0]);
}

// The selected statement's bounding box, projected, as a rectangle over the image
// (offset: a move being dragged, drawn before its render arrives).
function drawBox(bounds, offset) {
  const f = state.frame, box = $("selection-box");
  if (!bounds) {
    box.hidden = true;
    return;
  }
  const xs = [], ys = [];
  for (let k = 0; k < 8; k++) {
    const p = [0, 1, 2].map((a) => ((k >> a) & 1 ? bounds.max[a] : bounds.min[a]) + offset[a]);
    const [x, y] = project(f.camera, f.width, f.height, p);
    xs.push(x);
    ys.push(y);
  }
  const scale = img.clientWidth / f.width;
  const ox = img.offsetLeft, oy = img.offsetTop;
  box.style.left = ox + Math.min(...xs) * scale + "px";
  box.style.top = oy + Math.min(...ys) * scale + "px";
  box.style.width = (Math.max(...xs) - Math.min(...xs)) * scale + "px";
  box.style.height = (Math.max(...ys) - Math.min(...ys)) * scale + "px";
  box.hidden = false;
}

// ---- property panel: the selected statement's numeric arguments ----
function showProperties() {
  const panel = $("properties");
  panel.innerHTML = "";
  const src = textarea.value;
  if (state.selection == null || state.selection > src.length) {
    panel.innerHTML = '<p class="hint">Click an object to select it; drag it to move it (Shift: up/down).</p>';
    return;
  }
  const chain = M.callChain(src, state.selection);
  if (!chain.length) {
    panel.innerHTML = '<p class="hint">This statement has no arguments to edit here.</p>';
    return;
  }
  chain.forEach((call, ci) => {
    const row = document.createElement("div");
    row.className = "call";
    row.innerHTML = `<span class="call-name"></span>`;
    row.firstChild.textContent = call.name;
    call.args.forEach((a, ai) => {
      const values = M.numbers(a.text);
      const label = document.createElement("label");
      label.textContent = (a.name || `#${ai + 1}`) + " ";
      if (!values) {
        const code = document.createElement("code");
        code.textContent = a.text.length > 30 ? a.text.slice(0, 30) + "…" : a.text;
        label.appendChild(code);
      } else {
        values.forEach((v, k) => {
          const input = document.createElement("input");
          input.type = "number";
          input.step = "any";
          input.value = M.format(v);
          input.dataset.call = ci;
          input.dataset.arg = ai;
          input.dataset.component = k;
          input.title = values.length > 1 ? `${a.name || call.name} [${k}]` : a.name || call.name;
          input.addEventListener("change", () => {
            const now = M.callChain(textarea.value, state.selection)[ci].args[ai];
            const vals = M.numbers(now.text);
            const x = Number(input.value);
            if (!vals || !Number.isFinite(x)) return;
            vals[k] = x;
            editSource(M.setArgument(textarea.value, state.selection, ci, ai, vals));
          });
          // A handle to drag sideways: the number follows the mouse (a grid step per pixel;
          // a degree for angles, 1 for counts such as $fn).
          const handle = document.createElement("span");
          handle.className = "scrub";
          handle.textContent = "\u2194";
          handle.title = "drag sideways to change";
          handle.dataset.call = ci;
          handle.dataset.arg = ai;
          handle.dataset.component = k;
          handle.addEventListener("mousedown", (e) => {
            e.preventDefault();
            const name = a.name || "";
            const unit = call.name === "rotate" || name === "angle" || name === "twist" ? 1
              : name.startsWith("$") || name === "slices" ? 1 : snapStep();
            scrub = { x: e.clientX, start: state.selection, ci, ai, k, v0: v, unit, base: textarea.value, undo: false };
          });
          label.appendChild(handle);
          label.appendChild(input);
        });
      }
      row.appendChild(label);
    });
    panel.appendChild(row);
  });
}

// ---- text edits made on screen (undoable), typing ----
function editSource(text, keepUndo) {
  if (!keepUndo) {
    state.undo.push({ text: textarea.value, selection: state.selection });
    state.redo = [];
  }
  const top = textarea.scrollTop;
  state.typing = false;  // an on-screen edit ends a burst of typing
  textarea.value = text;
  textarea.scrollTop = top;
  onTextChanged();
  requestRender();
}

function onTextChanged() {
  if (!state.typing) state.lastText = textarea.value;
  document.title = (textarea.value !== state.saved ? "● " : "") + state.file + " — render3d edit";
  $("filename").textContent = (textarea.value !== state.saved ? "● " : "") + state.file.split("/").pop();
  $("filename").title = state.file;
  refreshGutter();
  showProperties();
}

let typingTimer = null;
textarea.addEventListener("input", () => {
  // A burst of typing is one step of Edit > Undo, so that undoing an on-screen edit made
  // before it never silently drops what was typed since.
  if (!state.typing) {
    state.undo.push({ text: state.lastText, selection: null });
    state.redo = [];
    state.typing = true;
  }
  state.lastText = textarea.value;
  // Typing may move the selected statement: drop the selection rather than point elsewhere.
  state.selection = null;
  $("selection-box").hidden = true;
  onTextChanged();
  clearTimeout(typingTimer);
  typingTimer = setTimeout(() => {
    state.typing = false;
    requestRender();
  }, 400);
});
textarea.addEventListener("scroll", refreshBands);
textarea.addEventListener("click", () => {
  // A click in the text selects the innermost statement under the caret (its numbers go to
  // the panel; a top-level one is also tinted in the image).
  const inner = M.innermostStatement(textarea.value, textarea.selectionStart);
  if (inner.start != null && inner.start !== state.selection) select(inner.start);
});

// ---- menus ----
function closeMenus() {
  for (const m of document.querySelectorAll(".menu.open")) m.classList.remove("open");
}

for (const m of document.querySelectorAll(".menu")) {
  m.querySelector(".menu-title").addEventListener("click", (e) => {
    e.stopPropagation();
    const open = m.classList.contains("open");
    closeMenus();
    if (!open) m.classList.add("open");
  });
  m.querySelector(".menu-title").addEventListener("mouseenter", () => {
    if (document.querySelector(".menu.open") && !m.classList.contains("open")) {
      closeMenus();
      m.classList.add("open");
    }
  });
}
document.addEventListener("click", closeMenus);
document.addEventListener("keydown", (e) => {
  if (e.key !== "Escape") return;
  closeMenus();
  // Out of a part, back to its top-level statement.
  if (document.activeElement !== textarea && state.selection != null) {
    // A double-clicked part goes back to the statement clicked (a module's call, not its body).
    const part = state.part && state.part.start === state.selection ? state.part : null;
    const path = M.innermostStatement(textarea.value, state.selection).path;
    if (part && part.top != null) select(part.top);
    else if (path.length > 1) select(path[0]);
  }
});

const actions = {
  save, reload, render: requestRender,
  undo() {
    const u = state.undo.pop();
    if (!u) return;
    state.redo.push({ text: textarea.value, selection: state.selection });
    state.selection = u.selection;
    editSource(u.text, true);
  },
  redo() {
    const r = state.redo.pop();
    if (!r) return;
    state.undo.push({ text: textarea.value, selection: state.selection });
    state.selection = r.selection;
    editSource(r.text, true);
  },
  delete() {
    if (state.selection == null) return;
    const at = state.selection;
    state.selection = null;
    editSource(M.deleteStatement(textarea.value, at));
  },
  duplicate() {
    if (state.selection == null) return;
    const src = textarea.value, end = M.statementEnd(src, state.selection);
    const r = M.insertStatement(src, end, src.slice(state.selection, end));
    const step = state.frame ? snapStep() * 10 : 1;
    state.selection = r.start;
    editSource(M.translateStatement(r.source, r.start, [step, step, 0]));
  },
  axes() {
    state.axes = !state.axes;
    requestRender();
  },
  fit() {
    state.camera = null;
    state.view = null;
    requestRender();
  },
  help: () => $("help-dialog").showModal(),
  about: () => $("about-dialog").showModal(),
};

document.querySelectorAll("[data-action]").forEach((b) => b.addEventListener("click", () => { closeMenus(); actions[b.dataset.action](); }));
document.querySelectorAll("[data-insert]").forEach((b) =>
  b.addEventListener("click", () => {
    closeMenus();
    const src = textarea.value;
    const after = state.selection != null ? M.statementEnd(src, state.selection) : src.length;
    const r = M.insertStatement(src, after, b.dataset.insert);
    state.selection = r.start;
    editSource(r.source);
  }));
document.querySelectorAll("[data-view]").forEach((b) =>
  b.addEventListener("click", () => { closeMenus(); state.view = b.dataset.view; requestRender(); }));
document.querySelectorAll("[data-projection]").forEach((b) =>
  b.addEventListener("click", () => {
    closeMenus();
    state.projection = b.dataset.projection;
    if (state.camera) state.camera = { ...state.camera, projection: state.projection };
    requestRender();
  }));
document.querySelectorAll("[data-shading]").forEach((b) =>
  b.addEventListener("click", () => { closeMenus(); state.shading = b.dataset.shading; requestRender(); }));

// The Select menu: every top-level statement that made something, by name and line.
function updateSelectMenu() {
  const menu = $("select-items");
  menu.innerHTML = "";
  for (const st of state.frame ? state.frame.statements : []) {
    const b = document.createElement("button");
    // Its call chain as written ("translate sphere"), else the module it calls.
    const chain = st.in_main ? M.callChain(state.frame.source, M.indexOf(state.frame.source, st.line, st.column)) : [];
    b.textContent = chain.length ? chain.map((c) => c.name).join(" ") : st.name || "statement";
    const where = document.createElement("kbd");
    where.textContent = st.in_main ? `line ${st.line}` : `${st.file.split("/").pop()}:${st.line}`;
    b.appendChild(where);
    b.disabled = !st.in_main;
    b.dataset.line = st.line;
    b.addEventListener("click", () => {
      closeMenus();
      if (state.frame.source === textarea.value) select(M.indexOf(textarea.value, st.line, st.column));
    });
    menu.appendChild(b);
  }
  if (!menu.childElementCount) menu.innerHTML = '<button disabled>nothing drawn</button>';
}

function updateMenuChecks() {
  $("axes-item").classList.toggle("checked", state.axes);
  document.querySelectorAll("[data-projection]").forEach((b) => b.classList.toggle("checked", b.dataset.projection === state.projection));
  document.querySelectorAll("[data-shading]").forEach((b) => b.classList.toggle("checked", b.dataset.shading === state.shading));
}

const nudges = { ArrowRight: [1, 0, 0], ArrowLeft: [-1, 0, 0], ArrowUp: [0, 1, 0], ArrowDown: [0, -1, 0],
                 PageUp: [0, 0, 1], PageDown: [0, 0, -1] };

document.addEventListener("keydown", (e) => {
  const inText = document.activeElement === textarea || document.activeElement.tagName === "INPUT";
  if ((e.ctrlKey || e.metaKey) && e.key === "s") { e.preventDefault(); save(); }
  else if (e.key === "F5") { e.preventDefault(); requestRender(); }
  else if (!inText && (e.ctrlKey || e.metaKey) && e.key === "z") { e.preventDefault(); actions.undo(); }
  else if (!inText && (e.ctrlKey || e.metaKey) && e.key === "y") { e.preventDefault(); actions.redo(); }
  else if (!inText && (e.key === "Delete" || e.key === "Backspace")) { e.preventDefault(); actions.delete(); }
  else if (!inText && nudges[e.key] && state.selection != null && state.frame) {
    // Arrow keys move the selection one grid step in x/y (PageUp/PageDown: z), Shift: ten.
    e.preventDefault();
    const k = (e.shiftKey ? 10 : 1) * snapStep();
    editSource(M.translateStatement(textarea.value, state.selection, nudges[e.key].map((x) => x * k)));
  }
});

// ---- file ----
async function save() {
  const text = textarea.value;
  const r = await post("/api/save", { source: text });
  if (r.ok) {
    state.saved = text;
    onTextChanged();
    setStatus(`saved ${r.bytes} bytes to ${r.file}`);
  } else setStatus("save failed: " + r.error);
}

async function reload() {
  if (textarea.value !== state.saved && !confirm("Discard the changes not saved?")) return;
  const r = await get("/api/source");
  state.file = r.file;
  state.saved = r.source;
  state.selection = null;
  textarea.value = r.source;
  onTextChanged();
  requestRender();
}

// Automatic reload (as OpenSCAD's "Automatic Reload and Preview"): when the file changes on
// disk (another editor saved it) and the text here has no unsaved changes, the text follows.
async function watchFile() {
  try {
    const r = await get("/api/source");
    if (r.source !== state.saved && textarea.value === state.saved && !drag) {
      state.saved = r.source;
      state.selection = null;
      textarea.value = r.source;
      onTextChanged();
      requestRender();
      setStatus("reloaded: the file changed on disk");
    } else if (r.source !== state.saved && textarea.value !== state.saved) {
      setStatus("the file changed on disk; File > Reload to take it (your changes would be lost)");
    }
  } catch (e) {
    setStatus("the server does not answer");
  }
  setTimeout(watchFile, 1000);
}

// ---- plumbing ----
function setStatus(text) { $("status").textContent = text; }

async function get(url) {
  const r = await fetch(url);
  return r.json();
}

async function post(url, body) {
  const r = await fetch(url, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  return r.json();
}

img.addEventListener("load", () => { state.loading = false; showSelection(); });
img.addEventListener("error", () => { state.loading = false; });

window.addEventListener("beforeunload", (e) => {
  if (textarea.value !== state.saved) e.preventDefault();
});
window.addEventListener("resize", () => { clearTimeout(typingTimer); typingTimer = setTimeout(requestRender, 200); });
