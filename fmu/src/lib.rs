//! FMI 2.0 co-simulation: the C ABI layer (written once) and the model adapters.
