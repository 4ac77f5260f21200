//! Network presets (filled in below).
