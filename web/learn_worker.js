// A web worker that runs a share of every PoWER batch for the page
// (src/app/worker_pool.rs starts it; src/app/worker_entry.rs is its Rust side).
// It loads the page's own wasm module, sent as a compiled WebAssembly.Module,
// through the page's wasm-bindgen glue, and talks to the other workers over
// MessagePorts, so a batch never waits for the page's frames.
let wasm = null;
let peers = [];
// When this worker last sent a share (ms); null after a setup or target change.
let last = null;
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

function fail(err) {
  postMessage({ failed: String((err && err.message) || err) });
}

function work() {
  try {
    const t0 = performance.now();
    const msg = wasm.lcl_worker_compute();
    if (msg === "") return;
    const t1 = performance.now();
    for (const p of peers) p.postMessage(msg);
    postMessage({ msg, busy: t1 - t0, interval: last === null ? -1 : t1 - last });
    last = t1;
    kick();
  } catch (err) {
    fail(err);
  }
}

function fromPeer(ev) {
  try {
    const reply = wasm.lcl_worker_receive(ev.data);
    if (reply !== "") postMessage({ msg: reply });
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
      kick();
    } else if (m.target !== undefined) {
      wasm.lcl_worker_target(m.generation, m.target);
      last = null;
      kick();
    }
  } catch (err) {
    fail(err);
  }
};
