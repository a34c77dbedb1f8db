//! What the world does to a walk that the controller is not told of: a push on the torso
//! and ground that is not flat at z = 0 (a step, or rough ground).
//!
//! Owns where and when they act; the hybrid simulator ([`super::hybrid`]) applies them.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A horizontal force on the torso's centre of mass, held over whole control ticks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    /// When it starts, s (it acts from the first tick at or after this).
    pub start: f64,
    /// How long it lasts, s.
    pub duration: f64,
    /// The force, N (positive forward); the impulse is force × duration.
    pub force: f64,
}

impl Push {
    /// The force during the tick that starts at `t` (ticks of length `h`).
    pub(crate) fn force_at(&self, t: f64, h: f64) -> Option<f64> {
        // Half a tick of slack so that the window is whole ticks despite round-off in t.
        (t >= self.start - 0.5 * h && t < self.start + self.duration - 0.5 * h)
            .then_some(self.force)
    }
}

/// The ground under the walk where it is not flat at z = 0: tiles, one a landing, that the
/// controller does not know of. In the sagittal plane the feet overlap, so each foot has its
/// own lane: the swing foot is over the tile it lifted from while behind the middle of the
/// stance sole and over the tile it lands on once ahead of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ground {
    /// A step up or down: `height` from the landing that ends step `step` on (0: the first
    /// step), and there for the rest of the walk.
    Step {
        /// The step whose landing is the first on the new height.
        step: u32,
        /// The new height, m.
        height: f64,
    },
    /// Rough ground: from the landing that ends step `from_step` on, every landing on its own
    /// height, uniform in ±`amplitude` about z = 0 and independent tile to tile (drawn from
    /// `seed`), so that one landing may be 2 · `amplitude` above or below the last.
    Uneven {
        /// The step whose landing is the first on a drawn height.
        from_step: u32,
        /// Half the range of the heights, m.
        amplitude: f64,
        /// Seed of the heights.
        seed: u64,
    },
}

impl Ground {
    /// Height of tile `j`: tile 0 is where the walk starts, tile j + 1 is where step j lands.
    #[must_use]
    pub fn tile(&self, j: i64) -> f64 {
        match *self {
            Self::Step { step, height } => {
                if j > i64::from(step) {
                    height
                } else {
                    0.0
                }
            }
            Self::Uneven {
                from_step,
                amplitude,
                seed,
            } => {
                if j > i64::from(from_step) {
                    // Its own generator for each tile, so a tile's height does not depend on
                    // which tiles were asked for before it.
                    let tile_seed =
                        seed.wrapping_add((j as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
                    let u: f64 = ChaCha8Rng::seed_from_u64(tile_seed).random();
                    amplitude * (2.0 * u - 1.0)
                } else {
                    0.0
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uneven_ground_is_flat_until_its_step_then_drawn_within_its_amplitude() {
        let ground = Ground::Uneven {
            from_step: 2,
            amplitude: 0.01,
            seed: 7,
        };
        for j in -3..=2 {
            assert_eq!(ground.tile(j), 0.0);
        }
        let tiles: Vec<f64> = (3..2003).map(|j| ground.tile(j)).collect();
        assert!(tiles.iter().all(|h| h.abs() <= 0.01));
        let mean = tiles.iter().sum::<f64>() / tiles.len() as f64;
        assert!(mean.abs() < 5e-4, "mean {mean}");
        let (lo, hi) = tiles
            .iter()
            .fold((0.0_f64, 0.0_f64), |(lo, hi), &h| (lo.min(h), hi.max(h)));
        assert!(lo < -0.0099 && hi > 0.0099, "range {lo}..{hi}");
        // A tile is its own draw: asked again, or after others, the same height.
        assert_eq!(ground.tile(10), tiles[7]);
        let other = Ground::Uneven {
            from_step: 2,
            amplitude: 0.01,
            seed: 8,
        };
        assert_ne!(other.tile(10), ground.tile(10));
    }

    #[test]
    fn a_ground_step_is_the_new_height_from_its_landing_on() {
        let ground = Ground::Step {
            step: 4,
            height: -0.02,
        };
        // Step 4 lands on tile 5.
        assert_eq!(ground.tile(4), 0.0);
        assert_eq!(ground.tile(5), -0.02);
        assert_eq!(ground.tile(60), -0.02);
    }
}
