//! The `mrarm` binary: a subcommand runs batch work; without one it opens the desktop app
//! (with the `app` feature) or prints help.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    use clap::Parser;
    // a closed pipe (`mrarm keys | head`) ends the output quietly, as with other Unix tools
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let text = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .unwrap_or("");
        if text.contains("failed printing to stdout") && text.contains("Broken pipe") {
            std::process::exit(0);
        }
        default_hook(info);
    }));
    let cli = mrarm_cli::Cli::parse();
    #[cfg(feature = "app")]
    if cli.command.is_none() {
        std::process::exit(run_desktop());
    }
    std::process::exit(mrarm_cli::main_with(cli));
}

/// Opens the desktop app; returns the exit code.
#[cfg(all(feature = "app", not(target_arch = "wasm32")))]
fn run_desktop() -> i32 {
    let options = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_inner_size([1400.0, 900.0])
            .with_title("mrarm"),
        ..Default::default()
    };
    let result = eframe::run_native(
        "mrarm",
        options,
        Box::new(|cc| {
            let mut app = mrarm_app::MrArmApp::new(cc, &[]);
            app.persist_file = mrarm_app::platform::persist::native_path();
            if let Some(json) = app
                .persist_file
                .as_ref()
                .and_then(|p| std::fs::read_to_string(p).ok())
            {
                app.restore(&cc.egui_ctx, &json, true);
            }
            Ok(Box::new(app))
        }),
    );
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: cannot open the desktop app: {e}");
            2
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {
    mrarm_app::platform::web::start();
}

/// Test hook (browser): the app's state as JSON: time, dC, metrics, parameters, widget rectangles.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn mrarm_state() -> String {
    mrarm_app::platform::web::state_json()
}

/// Test hook (browser): sets a scenario key to a value in TOML syntax (see `mrarm keys`).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn mrarm_set(key: &str, value: &str) {
    mrarm_app::platform::web::set(key, value)
}

/// Test hook (browser): runs `seconds` of simulated time at the next frame, as the fastest
/// speed would, without drawing them (the endurance test).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn mrarm_advance(seconds: f64) {
    mrarm_app::platform::web::advance(seconds)
}

/// The panic message, if the app panicked (the page polls it to show a readable message).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn mrarm_panic() -> Option<String> {
    mrarm_app::platform::web::panic_message()
}
