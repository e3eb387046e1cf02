// Glue between the page and the WebAssembly viewer (kgp-web.js):
//  - workarounds for Emscripten 3.1.6's GLFW: high-DPI canvas sizing, clipboard, touch input,
//    wheel deltas as notches, Backspace/Tab kept for the page's own text fields, no accidental
//    fullscreen;
//  - a visible stop (with Reload and the experiment's link) if the module fails;
//  - share links (web/share_link.js), opening files (upload or drop) and downloads;
//  - an HTML mirror of the key numbers for screen readers;
//  - the test API on window.kgp (see docs/viewer.md).
// Text goes to the viewer as bytes in its heap with a length (never through ccall's strings,
// which are copied onto the 5 MB stack): bad text is refused by the viewer with a message.
'use strict';

(function () {
  const canvas = document.getElementById('canvas');
  const LONG_LINK = 2000;
  const shareLink = window.kgpShareLink;
  let runtimeReady = false;
  let resolveReady, rejectReady;
  const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });

  // The last resort, for a failure inside the WebAssembly module (a bug, a trap): say so on the
  // page, since the viewer no longer draws, with Reload and, if the module can still tell, a
  // link to the experiment as it was.
  function stopped(what) {
    const box = document.getElementById('stopped');
    if (!box.hidden) return;
    document.getElementById('stopped-what').textContent = String(what && what.message ? what.message : what);
    box.hidden = false;
    let experiment = null;
    try {
      experiment = Module.ccall('kgp_experiment_json', 'string', [], []);
    } catch (e) {
      return;  // the module cannot say: Reload alone
    }
    shareLink.encode(experiment, window.location.href).then((link) => {
      const a = document.getElementById('stopped-link');
      a.href = link;
      a.hidden = false;
    }, () => {});
  }
  document.getElementById('stopped-reload').onclick = () => window.location.reload();
  const isTrap = (e) => e instanceof WebAssembly.RuntimeError || /RuntimeError|unreachable/.test(String(e));
  window.addEventListener('error', (e) => { if (isTrap(e.error || e.message)) stopped(e.error || e.message); });
  window.addEventListener('unhandledrejection', (e) => { if (isTrap(e.reason)) stopped(e.reason); });
  function call(name, ret, types, args) {
    try {
      return Module.ccall(name, ret, types || [], args || []);
    } catch (e) {
      stopped(typeof e === 'number' ? 'an uncaught C++ exception' : e);
      throw e;
    }
  }

  // Calls `name` with each of `texts` (a string, sent as UTF-8, or bytes: a Uint8Array or an
  // ArrayBuffer) as a pointer and a length, then `numbers`.
  const encoder = new TextEncoder();
  function callWithText(name, ret, texts, numbers = []) {
    const pointers = [];
    try {
      const args = [];
      for (const t of texts) {
        const bytes = t instanceof Uint8Array ? t : t instanceof ArrayBuffer ? new Uint8Array(t) : encoder.encode(String(t));
        const at = Module._malloc(Math.max(1, bytes.length));
        if (!at) throw new Error(`no memory for ${bytes.length} bytes`);
        pointers.push(at);
        Module.HEAPU8.set(bytes, at);  // after the malloc, which may have grown the heap
        args.push(at, bytes.length);
      }
      args.push(...numbers);
      return call(name, ret, args.map(() => 'number'), args);
    } finally {
      for (const at of pointers) Module._free(at);
    }
  }
  const json = (name, types, args) => JSON.parse(call(name, 'string', types, args));
  const jsonWithText = (name, texts) => JSON.parse(callWithText(name, 'string', texts));
  const notify = (message, error) => callWithText('kgp_notify', null, [message], [error ? 1 : 0]);

  // --- Emscripten module --------------------------------------------------------------------
  window.Module = {
    canvas,
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    setStatus: (text) => { const el = document.getElementById('loading'); if (el && text) el.textContent = text; },
    onAbort: (what) => { stopped(what); rejectReady(what); },
  };

  function download(name, contents) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([contents], { type: name.endsWith('.csv') ? 'text/csv' : 'application/json' }));
    a.download = name;
    document.body.appendChild(a);
    a.click();
    setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
  }

  function showShare(link, experimentJson) {
    const box = document.getElementById('share');
    document.getElementById('share-link').value = link;
    document.getElementById('share-warn').hidden = link.length <= LONG_LINK;
    document.getElementById('share-hint').hidden = true;
    document.getElementById('share-copy').textContent = 'Copy link';
    document.getElementById('share-file').onclick = () => download('experiment.json', experimentJson);
    box.style.display = 'block';
    document.getElementById('share-link').select();
  }
  document.getElementById('share-close').onclick = () => {
    document.getElementById('share').style.display = 'none';
    canvas.focus();
  };
  // Copy link: "Copied" on the button for a while, or, where the page may not copy, the link
  // left selected with a hint to copy it by hand.
  const COPIED_MS = 2000;
  let copiedTimer = 0;
  document.getElementById('share-copy').onclick = async () => {
    const input = document.getElementById('share-link');
    const button = document.getElementById('share-copy');
    const hint = document.getElementById('share-hint');
    const copied = await copyText(input.value, input);
    clearTimeout(copiedTimer);
    hint.hidden = copied;
    if (!copied) {
      input.focus();
      input.select();
      return;
    }
    button.textContent = 'Copied';
    copiedTimer = setTimeout(() => { button.textContent = 'Copy link'; }, COPIED_MS);
  };

  // Puts `text` on the clipboard; resolves to whether that worked. The Clipboard API needs a
  // secure context (https, localhost); elsewhere (a plain-http server) the older way is to
  // select the text in a field — `field` if given, else a hidden one — and execCommand('copy').
  async function copyText(text, field) {
    if (navigator.clipboard && window.isSecureContext) {
      try {
        await navigator.clipboard.writeText(text);
        return true;
      } catch (e) { /* not allowed here (no focus, a policy): try the older way */ }
    }
    return copyBySelection(text, field);
  }
  function copyBySelection(text, field) {
    const input = field || document.createElement('textarea');
    const focused = document.activeElement;
    if (!field) {
      input.value = text;
      input.setAttribute('readonly', '');
      input.style.cssText = 'position: fixed; left: -9999px; top: 0; opacity: 0';
      document.body.appendChild(input);
    }
    input.focus();
    input.select();
    let copied = false;
    try {
      copied = document.execCommand('copy');
    } catch (e) { /* refused */ }
    if (!field) {
      input.remove();
      if (focused && focused.focus) focused.focus();
    }
    return copied;
  }

  // --- Files: the Open... button's upload, or a file dropped onto the page ------------------
  // At most one byte more than the viewer takes is read, so that it can refuse a longer file.
  async function openUpload(file) {
    let bytes;
    try {
      bytes = new Uint8Array(await file.slice(0, call('kgp_max_open_bytes', 'number') + 1).arrayBuffer());
    } catch (e) {
      notify(`${file.name} did not open: it cannot be read (${e.message})`, true);
      return;
    }
    api.openFile(file.name, bytes);  // a refusal shows its own message
  }
  const fileInput = document.getElementById('open-file');
  fileInput.addEventListener('change', () => {
    const file = fileInput.files[0];
    fileInput.value = '';
    if (file) openUpload(file);
  });
  const dropsFiles = (e) => e.dataTransfer && Array.from(e.dataTransfer.types || []).includes('Files');
  window.addEventListener('dragover', (e) => {
    if (!dropsFiles(e)) return;
    e.preventDefault();  // else the browser leaves the app to show the file
    e.dataTransfer.dropEffect = 'copy';
  }, true);
  window.addEventListener('drop', (e) => {
    if (!dropsFiles(e)) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    if (runtimeReady && e.dataTransfer.files.length > 0) openUpload(e.dataTransfer.files[0]);
  }, true);

  // --- The shell's callbacks (web/main.cpp calls these) ---------------------------------------
  window.kgpShell = {
    started() {
      runtimeReady = true;
      resize();
      openFromHash().then(() => {
        document.getElementById('intro').remove();
        canvas.focus();
        requestAnimationFrame(() => requestAnimationFrame(() => resolveReady(api)));
      }, rejectReady);
    },
    saveFile: download,
    openFile: () => fileInput.click(),
    shareLink: (experimentJson) => {
      shareLink.encode(experimentJson, window.location.href).then((link) => {
        history.replaceState(null, '', link);
        showShare(link, experimentJson);
      });
    },
    copy: (text) => { copyText(text); },
  };

  // A link that does not open, or whose experiment does not load, says why in the app (the
  // viewer's own message for the latter); the default experiment stays.
  async function openFromHash() {
    const lesson = /^#lesson=(.*)$/.exec(window.location.hash);
    if (lesson) return openLessonLink(decodeURIComponent(lesson[1]));
    const link = await shareLink.decode(window.location.hash);
    if (!link.ok) {
      if (link.code !== 'none') notify(`This share link does not open:\n${link.message[0].toUpperCase()}${link.message.slice(1)}.`, true);
      return;
    }
    const result = api.loadExperiment(link.text);
    if (result.ok && result.warnings.length) console.warn('shared experiment:', result.warnings.join('; '));
  }

  // A lesson link (#lesson=ID) opens that lesson; an unknown one says which lessons there are.
  function openLessonLink(id) {
    if (api.openLesson(id)) return;
    notify(`This link names no lesson "${id}". The lessons are: ${api.lessons().join(', ')}.`, true);
  }
  // The address follows the lesson open (a share link's address stays until another lesson opens).
  function followLesson(state) {
    if (!state.lesson) return;
    const hash = `#lesson=${encodeURIComponent(state.lesson)}`;
    const current = window.location.hash;
    if (current !== hash && (current === '' || current.startsWith('#lesson=') || state.lesson !== shownLesson))
      history.replaceState(null, '', hash);
    shownLesson = state.lesson;
  }
  let shownLesson = null;

  // --- High-DPI sizing ------------------------------------------------------------------------
  // GLFW works in canvas (device) pixels; the CSS keeps the canvas at the window's size.
  function resize() {
    if (!runtimeReady) return;
    const dpr = window.devicePixelRatio || 1;
    let w = Math.max(1, Math.round(window.innerWidth * dpr));
    let h = Math.max(1, Math.round(window.innerHeight * dpr));
    if (w === screen.width && h === screen.height) h -= 1;  // that exact size requests fullscreen
    call('kgp_resize', null, ['number', 'number', 'number'], [w, h, dpr]);
  }
  window.addEventListener('resize', resize);
  if (window.matchMedia) {
    const watchDpr = () => matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => { resize(); watchDpr(); }, { once: true });
    watchDpr();
  }

  // --- Waking the frame loop ----------------------------------------------------------------
  // The viewer skips its frames while nothing changes (web/main.cpp): any input on the page
  // wakes it. Registered first, so that no listener below can stop an event before it is seen.
  const WAKING_EVENTS = ['mousemove', 'mousedown', 'mouseup', 'mouseout', 'wheel', 'keydown', 'keyup', 'keypress',
                         'touchstart', 'touchmove', 'touchend', 'touchcancel', 'paste', 'focus', 'blur', 'resize'];
  const wake = () => { if (runtimeReady) call('kgp_wake'); };
  for (const type of WAKING_EVENTS) window.addEventListener(type, wake, { capture: true, passive: true });

  // --- Input workarounds (registered before GLFW's listeners, so they run first) --------------
  // Keys typed into the page's own fields stay there (GLFW would swallow Backspace and Tab).
  const forPage = (e) => e.target !== canvas && e.target !== document.body && /^(INPUT|TEXTAREA|BUTTON|SELECT)$/.test(e.target.tagName);
  for (const type of ['keydown', 'keypress', 'keyup'])
    window.addEventListener(type, (e) => { if (forPage(e)) e.stopImmediatePropagation(); }, true);
  // Wheel: Emscripten's GLFW hands ImGui the browser's raw deltas (about ±100 pixels a notch, in
  // the page's direction). They go to the viewer as notches, positive for wheel up as native
  // GLFW gives them: 100 pixels, 3 lines or a third of a page a notch, at most 3 an event.
  const WHEEL_UNIT = [100, 3, 1 / 3];  // per notch, by WheelEvent.deltaMode (pixel, line, page)
  const notches = (delta, mode) => Math.max(-3, Math.min(3, -delta / (WHEEL_UNIT[mode] || 100)));
  window.addEventListener('wheel', (e) => {
    if (e.target !== canvas) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    if (runtimeReady) call('kgp_wheel', null, ['number', 'number'], [notches(e.deltaX, e.deltaMode), notches(e.deltaY, e.deltaMode)]);
  }, { capture: true, passive: false });
  // A press reaches the viewer where it happened: ImGui 1.86 reads the cursor once a frame, so
  // a move that came after a press but before the next frame would move the press too (a drag
  // would start a step late, a quick click would land beside its button). Until a frame has
  // seen the press, later moves and releases wait, then go to GLFW in their order.
  let pressFrame = -1;  // kgp_frames_run when the press came, -1 when none waits
  const waiting = [];
  let replaying = false;
  function releaseWaiting() {
    if (call('kgp_frames_run', 'number') === pressFrame) return requestAnimationFrame(releaseWaiting);
    pressFrame = -1;
    replaying = true;
    for (const e of waiting.splice(0)) canvas.dispatchEvent(e);
    replaying = false;
  }
  window.addEventListener('mousedown', (e) => {
    if (e.target !== canvas || !runtimeReady || replaying || pressFrame >= 0) return;
    pressFrame = call('kgp_frames_run', 'number');
    requestAnimationFrame(releaseWaiting);
  }, true);
  for (const type of ['mousemove', 'mouseup'])
    window.addEventListener(type, (e) => {
      if (e.target !== canvas || pressFrame < 0 || replaying) return;
      e.stopImmediatePropagation();
      waiting.push(new MouseEvent(type, e));
    }, true);
  // Touch: GLFW does not move its cursor for touches, so replay them as mouse events.
  function replayTouch(e, mouseType) {
    const t = e.changedTouches[0];
    if (!t) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    const init = { clientX: t.clientX, clientY: t.clientY, button: 0, buttons: mouseType === 'mouseup' ? 0 : 1, bubbles: true };
    if (mouseType === 'mousedown') canvas.dispatchEvent(new MouseEvent('mousemove', init));
    canvas.dispatchEvent(new MouseEvent(mouseType, init));
  }
  canvas.addEventListener('touchstart', (e) => replayTouch(e, 'mousedown'), { capture: true, passive: false });
  canvas.addEventListener('touchmove', (e) => replayTouch(e, 'mousemove'), { capture: true, passive: false });
  canvas.addEventListener('touchend', (e) => replayTouch(e, 'mouseup'), { capture: true, passive: false });
  canvas.addEventListener('touchcancel', (e) => replayTouch(e, 'mouseup'), { capture: true, passive: false });
  // Clipboard: GLFW's is a no-op; ImGui reads what the page last saw pasted.
  window.addEventListener('paste', (e) => {
    if (!runtimeReady || forPage(e)) return;
    const text = e.clipboardData && e.clipboardData.getData('text/plain');
    if (text) callWithText('kgp_set_clipboard', null, [text]);
  }, true);

  // --- HTML mirror for screen readers -------------------------------------------------------
  setInterval(() => {
    if (!runtimeReady) return;
    const s = api.state();
    followLesson(s);
    const best = Number.isFinite(s.bestFitness) ? s.bestFitness.toPrecision(5) : '—';
    const entropy = Number.isFinite(s.entropy) ? s.entropy.toFixed(2) : '—';
    const text = `${s.experiment} (${s.method}): generation ${s.generation}, best fitness ${best}, entropy ${entropy}, ${s.running ? 'running' : 'paused'}`;
    const mirror = document.getElementById('mirror');
    if (mirror.textContent !== text) mirror.textContent = text;
  }, 1000);

  // --- window.kgp -----------------------------------------------------------------------------
  const api = {
    ready,
    state: () => json('kgp_state'),
    loadExperiment: (experiment) => {
      const text = typeof experiment === 'string' ? experiment : JSON.stringify(experiment);
      return jsonWithText('kgp_load_experiment', [text]);
    },
    // An experiment to run, or results to browse (a stats.csv, a report's summary.json), as
    // text or bytes: {ok, errors, warnings}.
    openFile: (name, text) => jsonWithText('kgp_open_file', [String(name), text]),
    results: () => json('kgp_results_state'),
    start: () => call('kgp_start'),
    pause: () => call('kgp_pause'),
    reset: () => call('kgp_reset'),
    step: (n = 1) => call('kgp_step', null, ['number'], [n]),
    setSpeed: (index) => call('kgp_set_speed', null, ['number'], [index]),
    compare: (on = true) => call('kgp_set_compare', null, ['number'], [on ? 1 : 0]),
    compareState: () => json('kgp_compare_state'),
    watchBest: () => call('kgp_watch_best'),
    continueRun: () => call('kgp_continue'),
    // The Experiment panel's pending edits: editDraft(patch) merges an object of experiment/1
    // keys (true if it was one); applyDraft() restarts with them (true if they load).
    editDraft: (patch) => callWithText('kgp_edit_draft', 'number', [typeof patch === 'string' ? patch : JSON.stringify(patch)]) === 1,
    applyDraft: () => call('kgp_apply_draft', 'number') === 1,
    discardDraft: () => call('kgp_discard_draft'),
    compareCsv: () => call('kgp_compare_csv', 'string'),
    exportComparison: () => call('kgp_export_comparison'),
    // The text size (1, 1.25, 1.5 or 2: the viewer's text size control).
    setTextScale: (scale) => call('kgp_set_text_scale', null, ['number'], [scale]),
    // Opens a lesson by id (true if it opened); lessons() lists the ids in menu order.
    openLesson: (id) => callWithText('kgp_open_lesson', 'number', [String(id)]) === 1,
    lessons: () => json('kgp_lessons'),
    // Frames the viewer has drawn onto the canvas since it started (none while it idles).
    framesDrawn: () => call('kgp_frames_drawn', 'number'),
    setFitness: (source) => jsonWithText('kgp_set_fitness', [source]),
    runGenerations: (n) => new Promise((resolve) => {
      call('kgp_run_generations', null, ['number'], [n]);
      const poll = () => (call('kgp_busy', 'number') ? requestAnimationFrame(poll) : resolve(api.state()));
      requestAnimationFrame(poll);
    }),
    statsCsv: () => call('kgp_stats_csv', 'string'),
    experimentJson: () => call('kgp_experiment_json', 'string'),
    bestControllerJson: () => call('kgp_best_controller_json', 'string'),
    shareLink: () => shareLink.encode(api.experimentJson(), window.location.href),
    // Where world point (x, y) mm appears, in CSS pixels of the page (for pointer automation).
    worldToClient: (x, y) => {
      const p = json('kgp_world_to_screen', ['number', 'number'], [x, y]);
      const rect = canvas.getBoundingClientRect();
      return { x: rect.left + p.x * rect.width / canvas.width, y: rect.top + p.y * rect.height / canvas.height, visible: p.visible };
    },
  };
  window.kgp = api;
})();
