//! The names of things that come in sixes and nines: the six actuated joints in the
//! coordinates' stance/swing labelling, and the nine extended coordinates. One vocabulary for
//! every table, CSV header, figure legend and log.

use super::model::{DOF, JOINTS, index};

/// An actuated joint, in the stance/swing labelling of the coordinates (θ_sa … θ_nsa).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Joint {
    /// θ_sa.
    StanceAnkle,
    /// θ_sk.
    StanceKnee,
    /// θ_sh.
    StanceHip,
    /// θ_nsh.
    SwingHip,
    /// θ_nsk.
    SwingKnee,
    /// θ_nsa.
    SwingAnkle,
}

impl Joint {
    /// The six, in the coordinates' order (and the order of a torque vector).
    pub const ALL: [Self; JOINTS] = [
        Self::StanceAnkle,
        Self::StanceKnee,
        Self::StanceHip,
        Self::SwingHip,
        Self::SwingKnee,
        Self::SwingAnkle,
    ];

    /// The short key of CSV columns and JSON fields: `sa`, `sk`, `sh`, `nsh`, `nsk`, `nsa`.
    #[must_use]
    pub const fn key(self) -> &'static str {
        match self {
            Self::StanceAnkle => "sa",
            Self::StanceKnee => "sk",
            Self::StanceHip => "sh",
            Self::SwingHip => "nsh",
            Self::SwingKnee => "nsk",
            Self::SwingAnkle => "nsa",
        }
    }

    /// The thesis's symbol: `θ_sa` … `θ_nsa`.
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::StanceAnkle => "θ_sa",
            Self::StanceKnee => "θ_sk",
            Self::StanceHip => "θ_sh",
            Self::SwingHip => "θ_nsh",
            Self::SwingKnee => "θ_nsk",
            Self::SwingAnkle => "θ_nsa",
        }
    }

    /// Its place among the extended coordinates q.
    #[must_use]
    pub const fn coordinate(self) -> usize {
        index::JOINT_START + self as usize
    }
}

/// The short keys of the nine extended coordinates: the stance foot's pose `px`, `pz`,
/// `sf`, then the joints' keys.
pub const COORDINATE_KEYS: [&str; DOF] = ["px", "pz", "sf", "sa", "sk", "sh", "nsh", "nsk", "nsa"];

const _: () = {
    let mut i = 0;
    while i < JOINTS {
        assert!(Joint::ALL[i] as usize == i);
        i += 1;
    }
    assert!(index::SA == Joint::StanceAnkle.coordinate());
    assert!(index::NSA == Joint::SwingAnkle.coordinate());
};
