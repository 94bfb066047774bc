//! The embedded DejaVu Sans, registered with plotters as `sans-serif` for the figures' text.

use std::sync::Once;

use plotters::style::FontStyle;

/// Registers DejaVu Sans (regular) as plotters' `sans-serif` family, once per process.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    });
}
