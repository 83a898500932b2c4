//! Solvers (filled by the problems/solvers issue).
