//! Errors of registering fingers and objects.

use crate::rapier::geometry::ColliderHandle;
use softgrasp_model::InputError;
use thiserror::Error;

/// Why a collider cannot take part in soft contacts.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SoftFingerError {
    /// The handle names no collider in the set.
    #[error("collider {0:?} is not in the collider set")]
    UnknownCollider(ColliderHandle),
    /// A finger must be a ball collider.
    #[error("finger collider {0:?} must be a ball (a disc in 2D)")]
    FingerNotABall(ColliderHandle),
    /// An object must be a cuboid or a convex polygon.
    #[error("object collider {0:?} must be a cuboid or a convex polygon")]
    ObjectNotConvexPolygon(ColliderHandle),
    /// The collider is already registered in the other role.
    #[error("collider {0:?} is already registered as a finger or an object")]
    AlreadyRegistered(ColliderHandle),
    /// A parameter is out of its range.
    #[error("{0}")]
    Parameter(#[from] InputError),
}
