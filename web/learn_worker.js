// A web worker that runs a share of every PoWER batch for the page
// (src/app/web/worker_pool.rs starts it; src/app/web/worker_entry.rs is its
// Rust side). It loads the page's own wasm module, sent as a compiled
// WebAssembly.Module, through the page's wasm-bindgen glue, and talks to the
// other workers over MessagePorts, so a batch never waits for the page's
// frames. Worker 0 sends the page each iteration it completes, and runs the
// page's fits in slices, sending the page each slice's progress.
let wasm = null;
let peers = [];
// When this worker last sent the page completed iterations (ms); null after a
// setup or target change.
let last = null;
// Time spent computing shares since then, ms.
let busy = 0;
let queued = false;

// Yields to the event loop between shares (a MessageChannel, not setTimeout,
// which nested calls clamp to 4 ms).
const tick = new MessageChannel();
tick.port1.onmessage = () => {
  queued = false;
  work();
};
function kick() {
  if (!queued) {
    queued = true;
    tick.port2.postMessage(null);
  }
}

// The fit's slices, on their own channel: between two, a new request or a
// stop from the page is heard.
const fitTick = new MessageChannel();
let fitQueued = false;
fitTick.port1.onmessage = () => {
  fitQueued = false;
  fitWork();
};
function fitKick() {
  if (!fitQueued) {
    fitQueued = true;
    fitTick.port2.postMessage(null);
  }
}

function fitWork() {
  try {
    const msg = wasm.lcl_worker_fit_step();
    if (msg !== "") postMessage({ fit: msg });
    if (wasm.lcl_worker_fit_busy()) fitKick();
  } catch (err) {
    fail(err);
  }
}

function fail(err) {
  postMessage({ failed: String((err && err.message) || err) });
}

// Sends the page the iterations completed since the last call (or an error), if any.
function sendCompleted() {
  const done = wasm.lcl_worker_completed();
  if (done === "") return;
  const now = performance.now();
  postMessage({ msg: done, busy, interval: last === null ? -1 : now - last });
  busy = 0;
  last = now;
}

function work() {
  try {
    const t0 = performance.now();
    const msg = wasm.lcl_worker_compute();
    if (msg !== "") {
      busy += performance.now() - t0;
      for (const p of peers) p.postMessage(msg);
    }
    // Completed iterations, or why this worker cannot go on.
    sendCompleted();
    if (msg !== "") kick();
  } catch (err) {
    fail(err);
  }
}

function fromPeer(ev) {
  try {
    const reply = wasm.lcl_worker_receive(ev.data);
    if (reply !== "") postMessage({ msg: reply });
    sendCompleted();
    kick();
  } catch (err) {
    fail(err);
  }
}

onmessage = async (e) => {
  const m = e.data;
  try {
    if (m.init) {
      wasm = await import(m.glue);
      wasm.initSync({ module: m.module });
      postMessage({ ready: true });
    } else if (m.setup !== undefined) {
      for (const p of peers) p.close();
      peers = m.ports || [];
      for (const p of peers) p.onmessage = fromPeer;
      postMessage({ setup: wasm.lcl_worker_setup(m.setup) });
      last = null;
      busy = 0;
      kick();
    } else if (m.fit !== undefined) {
      const err = wasm.lcl_worker_fit(m.fit);
      if (err !== "") fail(err);
      else fitKick();
    } else if (m.target !== undefined) {
      wasm.lcl_worker_target(m.generation, m.target);
      last = null;
      kick();
    }
  } catch (err) {
    fail(err);
  }
};
