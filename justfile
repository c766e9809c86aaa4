# Everyday commands. `cargo install just` if you want them; each recipe is plain cargo.

# The main job: the deepest analysis the workspace can do so far.
run:
    cargo run --release -- frames --robot fixtures/robots/k1207i.toml --q home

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

# The paper's reproduction (not built yet: runs the deepest analysis so far).
paper:
    cargo run --release -- frames --robot fixtures/robots/k1207i.toml --q home
