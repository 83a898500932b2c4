//! Problem types and the shared-autonomy loop (filled by later issues).
