//! The ring's dynamic stiffness against speed, through the facade `ringstiff::api`.
//!
//! The paper's model from rest to past its first critical speed, by `MethodChoice::Auto` (the
//! closed form below critical, the series at rest and past it), with the critical speed, the
//! resonance speeds below 4000 rpm and every warning the facade attaches.
//!
//! ```sh
//! cargo run --release --example stiffness_vs_speed
//! ```

use ringstiff::api::{resonance_speeds, stiffness, MethodChoice};
use shell::{Load, Model, Ring, Speed};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ring = Ring::dodge1965();
    let critical = ring.critical_speed()?;
    println!(
        "dodge1965, 1 lb inward; first critical speed {:.2} rpm",
        critical.rpm()
    );
    let resonances = resonance_speeds(&ring, Speed::from_rpm(4000.0)?);
    for (n, speed) in &resonances {
        println!("  modal resonance D({n}) = 0 at {:.2} rpm", speed.rpm());
    }
    println!("\n   rpm  method        regime         stiffness [lb/in]  [N/m]       warnings");
    for rpm in [0.0, 400.0, 1000.0, 2000.0, 2800.0, 3000.0, 3500.0, 4000.0] {
        let model = Model::new(ring, Speed::from_rpm(rpm)?, Load::from_lb(-1.0)?);
        let k = stiffness(&model, MethodChoice::Auto)?;
        let kinds: Vec<&str> = k.warnings.iter().map(|w| w.kind()).collect();
        println!(
            "  {rpm:4}  {:12}  {:13}  {:17.4}  {:10.1}  {}",
            k.method.name(),
            k.regime.name(),
            k.lb_per_in,
            k.n_per_m,
            kinds.join(", ")
        );
    }
    Ok(())
}
