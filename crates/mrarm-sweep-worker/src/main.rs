//! The sweep view's Web Worker module: the core alone, without the app, built for wasm32 by
//! Trunk (`web/index.html`, profile `wasm-worker`) and loaded by `web/sweep_worker.js`. Natively
//! it has nothing to do: `mrarm sweep` runs sweeps on the command line.

/// Runs one message of the sweep protocol ([`mrarm_sweep_worker::message`]).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn mrarm_sweep_worker(message: &str) -> String {
    mrarm_sweep_worker::message(message)
}

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!(
        "mrarm_sweep is the web page's sweep worker (built for wasm32 by trunk); on the command \
         line, run `mrarm sweep`"
    );
    std::process::exit(2);
}
