//! The C API (`fz_*`) for embedding the engine in C and C++ programs.
