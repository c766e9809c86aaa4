# Everyday commands. `cargo install just` if you want them; each recipe is plain cargo.

# The main job: the deepest analysis the workspace can do so far.
run:
    cargo run --release -- measure --robot fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf --tip panda_hand --q 0,-0.785,0,-2.356,0,1.571,0.785 --phi path-length --failure free-swinging

# The whole test suite (what CI runs after fmt and clippy).
test:
    cargo test --workspace

# Formatting and lints, as CI checks them.
lint:
    cargo fmt --all -- --check
    cargo clippy --workspace --all-targets -- -D warnings

# Criterion benchmarks.
bench:
    cargo bench --workspace

# The paper's reproduction (not built yet: runs the paper's Sec. VI-A measure at pose (37)).
paper:
    cargo run --release -- measure --robot fixtures/robots/k1207i.toml --q home --phi euclidean --failure calibration:0.1 --link 7
