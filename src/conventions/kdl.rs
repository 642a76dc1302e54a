//! Placeholder while the engine is written (replaced in this session).
