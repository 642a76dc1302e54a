//! The AFL++ binary: `fuzz TARGET` under `cargo afl fuzz`, `fuzz list` for the
//! targets, or `fuzz seed DIR` to write every target's seed corpus into
//! `DIR/TARGET/`.

use std::path::Path;

use semdyn_fuzz::targets;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("list") => {
            for (n, _) in targets::TARGETS {
                println!("{n}");
            }
        }
        Some("seed") => {
            let dir = Path::new(args.get(1).map_or("corpus", String::as_str));
            let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
            for (target, name, bytes) in targets::seeds(&root) {
                let d = dir.join(target);
                std::fs::create_dir_all(&d).expect("the seed directory can be made");
                std::fs::write(d.join(name), bytes).expect("a seed can be written");
            }
        }
        Some(name) => {
            let Some(target) = targets::find(name) else {
                eprintln!("no fuzz target {name:?}; the targets are:");
                for (n, _) in targets::TARGETS {
                    eprintln!("  {n}");
                }
                std::process::exit(2);
            };
            // No abort-on-panic hook: a panic semdyn catches on purpose (a bus
            // master that fails on a device's EEPROM) must stay caught; one that
            // reaches the loop still aborts, which AFL++ sees.
            afl::fuzz_nohook!(|data: &[u8]| target(data));
        }
        None => {
            eprintln!("usage: fuzz TARGET | fuzz list | fuzz seed DIR");
            std::process::exit(2);
        }
    }
}
