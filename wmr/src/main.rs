//! `wmr`: simulate robot scenarios, pack FMUs and reproduce the paper.

fn main() {
    eprintln!("wmr: not built yet");
    std::process::exit(2);
}
