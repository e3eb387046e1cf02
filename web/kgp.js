// Glue between the page and the WebAssembly viewer (kgp-web.js):
//  - workarounds for Emscripten 3.1.6's GLFW: high-DPI canvas sizing, clipboard, touch input,
//    Backspace/Tab kept for the page's own text fields, no accidental fullscreen;
//  - share links (#v1. + base64url(deflate-raw(JSON))), file upload and download;
//  - an HTML mirror of the key numbers for screen readers;
//  - the test API on window.kgp (see docs/viewer.md).
'use strict';

(function () {
  const canvas = document.getElementById('canvas');
  const LINK_PREFIX = '#v1.';
  const LONG_LINK = 2000;
  let runtimeReady = false;
  let resolveReady, rejectReady;
  const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });

  const call = (name, ret, types, args) => Module.ccall(name, ret, types || [], args || []);
  const json = (name, types, args) => JSON.parse(call(name, 'string', types, args));

  // --- Emscripten module --------------------------------------------------------------------
  window.Module = {
    canvas,
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    setStatus: (text) => { const el = document.getElementById('loading'); if (el && text) el.textContent = text; },
    onAbort: (what) => { document.getElementById('loading').textContent = 'The viewer stopped: ' + what; rejectReady(what); },
  };

  // --- Share links --------------------------------------------------------------------------
  async function pipe(bytes, stream) {
    const out = new Blob([bytes]).stream().pipeThrough(stream);
    return new Uint8Array(await new Response(out).arrayBuffer());
  }
  function toBase64Url(bytes) {
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }
  function fromBase64Url(text) {
    const s = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
    return bytes;
  }
  async function encodeLink(experimentJson) {
    const compact = JSON.stringify(JSON.parse(experimentJson));
    const packed = await pipe(new TextEncoder().encode(compact), new CompressionStream('deflate-raw'));
    const url = new URL(window.location.href);
    url.hash = LINK_PREFIX.slice(1) + toBase64Url(packed);
    return url.toString();
  }
  async function decodeHash(hash) {
    if (!hash.startsWith(LINK_PREFIX)) return null;
    const bytes = await pipe(fromBase64Url(hash.slice(LINK_PREFIX.length)), new DecompressionStream('deflate-raw'));
    return new TextDecoder().decode(bytes);
  }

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
    document.getElementById('share-file').onclick = () => download('experiment.json', experimentJson);
    box.style.display = 'block';
    document.getElementById('share-link').select();
  }
  document.getElementById('share-close').onclick = () => {
    document.getElementById('share').style.display = 'none';
    canvas.focus();
  };
  document.getElementById('share-copy').onclick = () => {
    const input = document.getElementById('share-link');
    copyText(input.value);
  };

  function copyText(text) {
    if (navigator.clipboard && window.isSecureContext) navigator.clipboard.writeText(text).catch(() => {});
  }

  // --- The shell's callbacks (web/main.cpp calls these) ---------------------------------------
  const fileInput = document.getElementById('open-file');
  fileInput.addEventListener('change', async () => {
    const file = fileInput.files[0];
    fileInput.value = '';
    if (!file) return;
    const result = api.openFile(file.name, await file.text());
    if (!result.ok) call('kgp_notify', null, ['string', 'number'], [result.errors.join('; '), 1]);
  });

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
      encodeLink(experimentJson).then((link) => {
        history.replaceState(null, '', link);
        showShare(link, experimentJson);
      });
    },
    copy: copyText,
  };

  async function openFromHash() {
    if (!window.location.hash.startsWith(LINK_PREFIX)) return;
    let text;
    try {
      text = await decodeHash(window.location.hash);
    } catch (e) {
      call('kgp_notify', null, ['string', 'number'], ['This link is damaged: ' + e.message, 1]);
      return;
    }
    const result = api.loadExperiment(text);
    if (!result.ok) call('kgp_notify', null, ['string', 'number'], ['The shared experiment did not load: ' + result.errors.join('; '), 1]);
    else if (result.warnings.length) console.warn('shared experiment:', result.warnings.join('; '));
  }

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

  // --- Input workarounds (registered before GLFW's listeners, so they run first) --------------
  // Keys typed into the page's own fields stay there (GLFW would swallow Backspace and Tab).
  const forPage = (e) => e.target !== canvas && e.target !== document.body && /^(INPUT|TEXTAREA|BUTTON|SELECT)$/.test(e.target.tagName);
  for (const type of ['keydown', 'keypress', 'keyup'])
    window.addEventListener(type, (e) => { if (forPage(e)) e.stopImmediatePropagation(); }, true);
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
    if (text) call('kgp_set_clipboard', null, ['string'], [text]);
  }, true);

  // --- HTML mirror for screen readers -------------------------------------------------------
  setInterval(() => {
    if (!runtimeReady) return;
    const s = api.state();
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
      return json('kgp_load_experiment', ['string'], [text]);
    },
    // An experiment to run, or results to browse (a stats.csv, a report's summary.json): {ok, errors, warnings}.
    openFile: (name, text) => json('kgp_open_file', ['string', 'string'], [name, text]),
    results: () => json('kgp_results_state'),
    start: () => call('kgp_start'),
    pause: () => call('kgp_pause'),
    reset: () => call('kgp_reset'),
    step: (n = 1) => call('kgp_step', null, ['number'], [n]),
    setSpeed: (index) => call('kgp_set_speed', null, ['number'], [index]),
    compare: (on = true) => call('kgp_set_compare', null, ['number'], [on ? 1 : 0]),
    compareState: () => json('kgp_compare_state'),
    watchBest: () => call('kgp_watch_best'),
    setFitness: (source) => json('kgp_set_fitness', ['string'], [source]),
    runGenerations: (n) => new Promise((resolve) => {
      call('kgp_run_generations', null, ['number'], [n]);
      const poll = () => (call('kgp_busy', 'number') ? requestAnimationFrame(poll) : resolve(api.state()));
      requestAnimationFrame(poll);
    }),
    statsCsv: () => call('kgp_stats_csv', 'string'),
    experimentJson: () => call('kgp_experiment_json', 'string'),
    bestControllerJson: () => call('kgp_best_controller_json', 'string'),
    shareLink: () => encodeLink(api.experimentJson()),
    // Where world point (x, y) mm appears, in CSS pixels of the page (for pointer automation).
    worldToClient: (x, y) => {
      const p = json('kgp_world_to_screen', ['number', 'number'], [x, y]);
      const rect = canvas.getBoundingClientRect();
      return { x: rect.left + p.x * rect.width / canvas.width, y: rect.top + p.y * rect.height / canvas.height, visible: p.visible };
    },
  };
  window.kgp = api;
})();
