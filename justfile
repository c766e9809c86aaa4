# Everyday commands. `cargo install just` if you want them; each recipe is plain cargo.

# The main job: the paper's four examples reproduced (table; SVG figures in target/paper).
run:
    cargo run --release -- paper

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

# Refresh the committed copy of the paper's figures in docs/figures.
paper:
    cargo run --release -- paper --out docs/figures

# Property tests at depth (10 000 cases each, release build; allow an hour or more).
test-deep:
    PROPTEST_CASES=10000 cargo test --workspace --release

# Refresh the committed scaling plot of `faultline bench --scaling` (δ̂, ∇δ̂, FK against n; about 30 s).
bench-scaling:
    cargo run --release -- bench --scaling --out docs/figures/bench-scaling.svg

# Refresh the README's workspace-map figure: the Panda, 10⁴ hand poses (about 6 min on 2 cores).
map-panda:
    cargo run --release -- map --robot fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf --tip panda_hand --grid 0.2:0.7:25,-0.4:0.4:20,0.2:0.8:20 --rpy 3.14159,0,0 --failure free-swinging --out target/map-panda.csv
    cargo run --release -- map-plot --map target/map-panda.csv --z 0.5 --out docs/figures/map-panda-best.svg
