//! Saving a text the app made (a CSV, a JSON summary): a download in the browser, a file on the
//! desktop. Returns what happened in the user's words, or why it failed.

/// Saves `text` as `name` (a file name in the browser; a path on the desktop, relative to the
/// working directory) with the media type `mime` (`text/csv`). `Ok` says where it went.
pub fn save_text(name: &str, mime: &str, text: &str) -> Result<String, String> {
    imp::save_text(name, mime, text)
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    pub fn save_text(name: &str, _mime: &str, text: &str) -> Result<String, String> {
        let path = std::path::Path::new(name.trim());
        if path.as_os_str().is_empty() {
            return Err("no file name given".into());
        }
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let shown = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        Ok(format!("saved {}", shown.display()))
    }
}

#[cfg(target_arch = "wasm32")]
mod imp {
    use std::cell::RefCell;
    use wasm_bindgen::JsCast;

    thread_local! {
        /// The object URL of the last download, released at the next one (by then its download
        /// is long under way; released at once, a slow browser may not have read it).
        static LAST_URL: RefCell<Option<String>> = const { RefCell::new(None) };
    }

    pub fn save_text(name: &str, mime: &str, text: &str) -> Result<String, String> {
        let err = |what: &str| format!("cannot download {name}: {what}");
        let doc = web_sys::window()
            .and_then(|w| w.document())
            .ok_or_else(|| err("no document"))?;
        let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text));
        let options = web_sys::BlobPropertyBag::new();
        options.set_type(mime);
        let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
            .map_err(|_| err("the browser refused the data"))?;
        let url =
            web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| err("no object URL"))?;
        let a = doc
            .create_element("a")
            .map_err(|_| err("no link element"))?;
        let _ = a.set_attribute("href", &url);
        let _ = a.set_attribute("download", name);
        let _ = a.set_attribute("style", "display:none");
        let a: web_sys::HtmlElement = a.dyn_into().map_err(|_| err("no link element"))?;
        if let Some(body) = doc.body() {
            let _ = body.append_child(&a);
        }
        a.click();
        a.remove();
        if let Some(previous) = LAST_URL.with(|l| l.borrow_mut().replace(url)) {
            let _ = web_sys::Url::revoke_object_url(&previous);
        }
        Ok(format!("downloaded {name}"))
    }
}
