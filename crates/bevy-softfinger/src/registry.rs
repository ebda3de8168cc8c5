//! The entity–collider mapping, and registering colliders with the pipeline
//! so that their collision groups stay the ones bevy_rapier writes.

use bevy::platform::collections::HashMap;
use bevy::prelude::*;
use bevy_rapier2d::prelude::CollisionGroups;
use bevy_rapier2d::rapier::prelude::{ColliderHandle, ColliderSet, InteractionGroups};
use rapier_softfinger::{SoftFingerError, SoftFingerPipeline};

/// What a registered entity is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Finger,
    Object,
}

/// A registered collider entity.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Registered {
    pub(crate) handle: ColliderHandle,
    pub(crate) role: Role,
    /// The game's own groups: its [`CollisionGroups`] component, `None` if it
    /// had none.
    pub(crate) game_groups: Option<CollisionGroups>,
    /// The groups the plugin wrote into the component.
    pub(crate) written: CollisionGroups,
}

/// The pipeline and the entity–collider mapping.
#[derive(Default)]
pub(crate) struct Registry {
    pub(crate) entities: HashMap<Entity, Registered>,
    /// Every registered collider's entity; kept until the events of its
    /// removal are published.
    pub(crate) by_handle: HashMap<ColliderHandle, Entity>,
}

impl Registry {
    /// Unregisters `entity`: the pipeline gives the Rapier collider (if it
    /// still exists) back the game's groups. Returns the record.
    pub(crate) fn remove(
        &mut self,
        entity: Entity,
        soft: &mut SoftFingerPipeline,
        colliders: &mut ColliderSet,
    ) -> Option<Registered> {
        let reg = self.entities.remove(&entity)?;
        match reg.role {
            Role::Finger => {
                soft.remove_finger(reg.handle, colliders);
            }
            Role::Object => {
                soft.remove_object(reg.handle, colliders);
            }
        }
        Some(reg)
    }

    /// Registers `entity`'s collider with the game's groups `game_groups`,
    /// and returns the groups to write into its component.
    pub(crate) fn insert(
        &mut self,
        entity: Entity,
        handle: ColliderHandle,
        finger: Option<rapier_softfinger::SoftFinger>,
        game_groups: Option<CollisionGroups>,
        soft: &mut SoftFingerPipeline,
        colliders: &mut ColliderSet,
    ) -> Result<CollisionGroups, SoftFingerError> {
        // The pipeline takes the collider's groups as the game's: make them
        // the game's, whatever an earlier registration left there.
        let own: InteractionGroups = game_groups.unwrap_or_default().into();
        if let Some(co) = colliders.get_mut(handle) {
            co.set_collision_groups(own);
        }
        let role = match finger {
            Some(f) => {
                soft.insert_finger(handle, f, colliders)?;
                Role::Finger
            }
            None => {
                soft.insert_object(handle, colliders)?;
                Role::Object
            }
        };
        let written: CollisionGroups = colliders
            .get(handle)
            .map_or(own, |co| co.collision_groups())
            .into();
        self.entities.insert(
            entity,
            Registered {
                handle,
                role,
                game_groups,
                written,
            },
        );
        self.by_handle.insert(handle, entity);
        Ok(written)
    }
}
