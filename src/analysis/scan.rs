//! Virtual frequency scan (in progress).
