//! `initial-condition`: q0 and q̇0 by the thesis's procedure, beside the thesis's own.

use clap::Args;
use controller::biped::thesis_initial_configuration;
use controller::biped::{BipedModel, Coordinates, JOINTS, Joint, THESIS_INITIAL_RATES};
use controller::walking::initial::initial_condition;
use experiments::error::RunError;

use crate::args::ConfigArgs;
use crate::error::CliError;

/// The command's options.
#[derive(Args)]
pub struct InitialConditionArgs {
    /// Print {"q0": [...], "qdot0": [...]} (six joint values each, θ_sa … θ_nsa) only.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    files: ConfigArgs,
}

/// Prints the initial condition.
pub fn run(args: &InitialConditionArgs) -> Result<(), CliError> {
    let (config, _) = args.files.load()?;
    let (controller, model, _) = config.build().map_err(RunError::from)?;
    let model = BipedModel::new(model).map_err(RunError::from)?;
    let ic = initial_condition(&model, &controller.gait).map_err(RunError::from)?;
    let joints = |v: &Coordinates| -> [f64; JOINTS] { Joint::ALL.map(|j| v[j.coordinate()]) };
    let (q0, qd0) = (joints(&ic.q), joints(&ic.qd));
    if args.json {
        println!("{}", serde_json::json!({ "q0": q0, "qdot0": qd0 }));
        return Ok(());
    }
    let thesis_q0 = joints(&thesis_initial_configuration(0.0));
    println!(
        "initial condition of {} by the thesis's procedure (section 5)",
        config.name
    );
    println!(
        "  Newton iterations {}, residual {:.1e}",
        ic.iterations, ic.residual
    );
    println!("  joint        q0 (this model)   q0 (thesis)   qdot0 (this model)   qdot0 (thesis)");
    for (i, joint) in Joint::ALL.iter().enumerate() {
        println!(
            "  {:<10} {:>+15.4} {:>+13.4} {:>+20.4} {:>+16.4}",
            joint.symbol(),
            q0[i],
            thesis_q0[i],
            qd0[i],
            THESIS_INITIAL_RATES[i]
        );
    }
    Ok(())
}
