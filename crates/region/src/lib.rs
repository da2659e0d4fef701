//! The active-corners region generator (Khetarpal, Tang & Jeannin).
