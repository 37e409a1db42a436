//! Every built-in term with what it needs, by method: the source of the catalogue of terms
//! (`docs/terms.md`, which the test `the_catalogue_of_terms_is_current` keeps in step with
//! the code and with every term declared here).

use crate::boundary::*;
use crate::dem::*;
use crate::edac::*;
use crate::fluid::*;
use crate::open_boundary::*;
use crate::shifting::*;
use crate::surface_tension::*;
use crate::tlsph::*;
use crate::wcsph::*;
use sph::TermInfo;

/// Each method's terms (a term generic over laws, at one of them: its needs are the same).
pub fn catalogue() -> Vec<(&'static str, Vec<TermInfo>)> {
    vec![
        (
            "wcsph",
            vec![
                TaitEquationOfState::info(),
                Continuity::info(),
                DensityDiffusionMolteniColagrossi::info(),
                DensityGradientSums::info(),
                RenormalisedDensityGradient::info(),
                DensityDiffusionAntuono::info(),
            ],
        ),
        (
            "edac",
            vec![
                EdacPressureEvolution::info(),
                AveragePressureSums::info(),
                AveragePressure::info(),
                PressureGradientAverage::info(),
            ],
        ),
        (
            "fluid",
            vec![
                PressureGradient::info(),
                SummationDensity::info(),
                UseSummationDensity::info(),
                MonaghanViscosity::info(),
                MorrisViscosity::info(),
                AdamiViscosity::info(),
                BackgroundPressure::info(),
                TransportVelocity::info(),
                TransportVelocityStress::info(),
                Gravity::info(),
                FluidStep::info(),
            ],
        ),
        (
            "boundary",
            vec![
                AdamiPressureSums::info(),
                AdamiPressureExtrapolation::info(),
                ClipNegativeWallPressure::info(),
                AdamiVelocitySums::info(),
                NoSlipWallVelocity::info(),
                RepulsiveWallForce::info(),
                RepulsiveWallStep::info(),
            ],
        ),
        (
            "open_boundary",
            vec![
                CharacteristicSums::info(),
                CharacteristicState::info(),
                MirrorPoint::info(),
                MirrorSums::info(),
                MirrorState::info(),
            ],
        ),
        (
            "tlsph",
            vec![
                KernelCorrectionSums::info(),
                KernelCorrection::info(),
                DeformationGradient::info(),
                StVenantKirchhoffStress::info(),
                StructureMomentum::info(),
                HourglassPenalty::info(),
                ClampedParticles::info(),
                StructureDamping::info(),
                FluidPressureOnStructure::info(),
                MovingWallPressureExtrapolation::info(),
                RecordAcceleration::info(),
                SolidStep::info(),
            ],
        ),
        (
            "dem",
            vec![
                Contact::<LinearLaw>::info(),
                WallContact::<LinearLaw>::info(),
                Friction::<LinearLaw>::info(),
                WallFriction::<LinearLaw>::info(),
                SpringFriction::<LinearLaw>::info(),
                WallSpringFriction::<LinearLaw>::info(),
                RollingResistance::<LinearLaw>::info(),
                WallRollingResistance::<LinearLaw>::info(),
                RollingSpring::<LinearLaw>::info(),
                WallRollingSpring::<LinearLaw>::info(),
                VelocityDamping::info(),
                SpinDamping::info(),
                GrainTravel::info(),
            ],
        ),
        (
            "surface_tension",
            vec![
                ColourGradient::info(),
                TrustedUnitNormal::info(),
                CurvatureSums::info(),
                ContinuumSurfaceForce::info(),
                CapillaryStep::info(),
                FreeSurfaceColourGradient::info(),
                SurfaceCurvatureSums::info(),
                MeanCurvatureSums::info(),
                FreeSurfaceForce::info(),
                AkinciNormal::info(),
                AkinciWallNormal::info(),
                AkinciSurfaceTension::info(),
                AkinciAdhesion::info(),
            ],
        ),
        (
            "shifting",
            vec![
                ShiftingSums::info(),
                WallVicinity::info(),
                SurfaceVicinity::info(),
                ShiftingVelocity::info(),
                FreeSurfaceShiftingVelocity::info(),
                MoveWithShifting::info(),
                AddShiftingToTransport::info(),
            ],
        ),
    ]
}

/// The catalogue as Markdown: per method, a table of its terms with the fields each reads
/// and writes, their kinds and roles (those of the first system the term lists).
pub fn markdown() -> String {
    let mut out = String::from(
        "# The built-in terms and what they need\n\n\
         Generated from the code (`sph::methods::catalogue::markdown`); the test\n\
         `the_catalogue_of_terms_is_current` (`tests/suite/dsl.rs`) fails when it is stale, and\n\
         `SPH_UPDATE_SNAPSHOTS=1 cargo test --test suite catalogue_of_terms` rewrites it.\n\n\
         A term serves any system that has the fields it reads and writes, by name and kind:\n\
         the systems listed are those it was written for, and a system of your own with\n\
         fields of the same names and kinds takes the term unchanged (`scene.pairs(mine,\n\
         walls, (PressureGradient,))`); a missing field is a compile error at that call that\n\
         names it. The role in brackets is the field's in the listed system: a derivative\n\
         `d_x` is the rate of a `#[state]` (or `#[velocity]`) field `x`; an `aux` field is\n\
         computed by an earlier pass; a `param` is one value for the system. Where a\n\
         neighbour lacks a field a formula reads (a wall has no viscosity), the term is\n\
         written once per neighbour type (`Contact` and `WallContact`), or the scene names\n\
         it only for the neighbours that have the field.\n",
    );
    for (method, terms) in catalogue() {
        out.push_str(&format!(
            "\n## `{method}`\n\n| Term | Declaration | Particle `a` reads | Neighbour `b` reads | Writes | Written for |\n|---|---|---|---|---|---|\n"
        ));
        for t in terms {
            let laws = if t.laws.is_empty() {
                String::new()
            } else {
                format!("<L: {}>", t.laws.join(", "))
            };
            let listed = if t.lists_b.is_empty() {
                t.lists_a.join(", ")
            } else {
                format!("{} with {}", t.lists_a.join(", "), t.lists_b.join(", "))
            };
            out.push_str(&format!(
                "| `{}{laws}`: {} | {} | {} | {} | {} | {listed} |\n",
                t.type_name,
                t.summary.replace('|', "\\|"),
                t.declaration,
                fields(t.reads_a, t.fields_a),
                fields(t.reads_b, t.fields_b),
                fields(t.writes, t.fields_a),
            ));
        }
    }
    out
}

/// `name` Kind (role), ... for fields of a system's declaration (a per-contact field by
/// its slots' kind).
fn fields(names: &[&str], declared: &[sph::FieldInfo]) -> String {
    if names.is_empty() {
        return "-".into();
    }
    names
        .iter()
        .map(
            |n| match declared.iter().find(|f| f.name == *n || f.group == *n) {
                Some(f) => {
                    let kind = match f.kind {
                        sph::FieldKind::Scalar => "Real",
                        sph::FieldKind::Vector => "Vector",
                        sph::FieldKind::Matrix => "Matrix",
                    };
                    let role = match f.group == *n {
                        true => "per contact".to_string(),
                        false => format!("{:?}", f.role).to_lowercase(),
                    };
                    format!("`{n}` {kind} ({role})")
                }
                None => format!("`{n}`"),
            },
        )
        .collect::<Vec<_>>()
        .join(", ")
}
