//! Network runs (below).
