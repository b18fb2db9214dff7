//! `neuform bench`: placeholder filled below.
use anyhow::Result;
use clap::Args;

#[derive(Args)]
pub struct BenchArgs {}

pub fn run(_: BenchArgs) -> Result<()> {
    Ok(())
}
