//! [`SoftFingerPlugin`]: its resource, its two systems around bevy_rapier's
//! step, and what they publish.

use crate::components::{SoftContact, SoftContactEvent, SoftContacts, SoftFinger, SoftObject};
use crate::registry::{Registered, Registry, Role};
use bevy::ecs::intern::Interned;
use bevy::ecs::schedule::ScheduleLabel;
use bevy::ecs::system::{StaticSystemParam, SystemParamItem};
use bevy::platform::collections::{HashMap, HashSet};
use bevy::prelude::*;
use bevy_rapier2d::pipeline::{ContactModificationContextView, PairFilterContextView};
use bevy_rapier2d::prelude::*;
use bevy_rapier2d::rapier::prelude::{
    ColliderHandle, ContactModificationContext, PairFilterContext, PhysicsHooks, SolverFlags,
};
use rapier_softfinger::{
    ContactEvent, ContactTiming, PairFilter, SoftFingerError, SoftFingerPipeline,
};
use std::marker::PhantomData;

/// Soft fingers on bevy_rapier2d's default context. `H` is the game's
/// [`BevyPhysicsHooks`], the same type as its `RapierPhysicsPlugin::<H>`
/// (`()` when it has none): the soft contact asks its contact-pair filter
/// about the finger–object pairs the game flagged. Add it beside
/// `RapierPhysicsPlugin`, in the same schedule.
pub struct SoftFingerPlugin<H = ()> {
    schedule: Interned<dyn ScheduleLabel>,
    group: Group,
    timing: ContactTiming,
    _hooks: PhantomData<fn() -> H>,
}

impl<H> Default for SoftFingerPlugin<H> {
    fn default() -> Self {
        Self {
            schedule: PostUpdate.intern(),
            group: Group::GROUP_32,
            timing: ContactTiming::default(),
            _hooks: PhantomData,
        }
    }
}

impl<H> SoftFingerPlugin<H> {
    /// Runs in `schedule` (bevy_rapier's: `PostUpdate` by default,
    /// `FixedUpdate` after its `in_fixed_schedule`).
    #[must_use]
    pub fn in_schedule(mut self, schedule: impl ScheduleLabel) -> Self {
        self.schedule = schedule.intern();
        self
    }

    /// The collision-group bit reserved for fingers ([`Group::GROUP_32`] by
    /// default): no other collider of the game may be a member of it.
    #[must_use]
    pub fn with_reserved_group(mut self, group: Group) -> Self {
        self.group = group;
        self
    }

    /// The pipeline's [`ContactTiming`].
    #[must_use]
    pub fn with_timing(mut self, timing: ContactTiming) -> Self {
        self.timing = timing;
        self
    }
}

/// The plugin's two system sets, in the plugin's schedule.
#[derive(SystemSet, Debug, Hash, PartialEq, Eq, Clone)]
pub enum SoftFingerSet {
    /// After bevy_rapier's `SyncBackend`: registrations follow the
    /// components, then the soft loads are added to the bodies.
    Begin,
    /// After bevy_rapier's `StepSimulation`, before its `Writeback`: the
    /// user forces are restored and the contacts published.
    End,
}

/// A collider the plugin could not register (a finger that is not a ball,
/// an object that is not convex, a parameter out of range). It is tried
/// again when its components change.
#[derive(Message, Clone, Debug, PartialEq)]
pub struct SoftRegistrationError {
    /// The collider's entity.
    pub entity: Entity,
    /// Why.
    pub error: SoftFingerError,
}

/// The plugin's state: the [`SoftFingerPipeline`] of the default context and
/// the entity–collider mapping.
#[derive(Resource)]
pub struct SoftFingerState {
    pipeline: SoftFingerPipeline,
    template: SoftFingerPipeline,
    registry: Registry,
    length_unit: Option<f32>,
    rejected: HashSet<Entity>,
    /// Events of unregistrations, published with the next step's.
    pending: Vec<SoftContactEvent>,
    /// Handles whose entities are dropped from the mapping once `pending`
    /// is published.
    dropped: Vec<ColliderHandle>,
    /// A step was begun and must be ended.
    begun: bool,
}

impl SoftFingerState {
    fn new(template: SoftFingerPipeline) -> Self {
        Self {
            pipeline: template.clone(),
            template,
            registry: Registry::default(),
            length_unit: None,
            rejected: HashSet::default(),
            pending: Vec::new(),
            dropped: Vec::new(),
            begun: false,
        }
    }

    /// The pipeline (its reports, events and settings).
    #[must_use]
    pub fn pipeline(&self) -> &SoftFingerPipeline {
        &self.pipeline
    }

    /// The Rapier collider of a registered finger or object entity.
    #[must_use]
    pub fn collider(&self, entity: Entity) -> Option<ColliderHandle> {
        self.registry.entities.get(&entity).map(|r| r.handle)
    }

    /// The entity of a registered Rapier collider.
    #[must_use]
    pub fn entity(&self, collider: ColliderHandle) -> Option<Entity> {
        self.registry.by_handle.get(&collider).copied()
    }

    /// How many fingers and objects are registered.
    #[must_use]
    pub fn registered(&self) -> usize {
        self.registry.entities.len()
    }

    fn entity_event(&self, e: &ContactEvent) -> Option<SoftContactEvent> {
        let pair =
            |f: &ColliderHandle, o: &ColliderHandle| Some((self.entity(*f)?, self.entity(*o)?));
        Some(match e {
            ContactEvent::Started { finger, object } => {
                let (finger, object) = pair(finger, object)?;
                SoftContactEvent::Started { finger, object }
            }
            ContactEvent::Ended { finger, object } => {
                let (finger, object) = pair(finger, object)?;
                SoftContactEvent::Ended { finger, object }
            }
        })
    }
}

impl<H> Plugin for SoftFingerPlugin<H>
where
    H: 'static + BevyPhysicsHooks,
    for<'w, 's> SystemParamItem<'w, 's, H>: BevyPhysicsHooks,
{
    fn build(&self, app: &mut App) {
        let template = SoftFingerPipeline::new()
            .with_pair_filter(PairFilter::CollisionGroups(
                bevy_rapier2d::rapier::prelude::Group::from_bits_retain(self.group.bits()),
            ))
            .with_timing(self.timing);
        app.insert_resource(SoftFingerState::new(template))
            .init_resource::<SoftContacts>()
            .add_message::<SoftContactEvent>()
            .add_message::<SoftRegistrationError>()
            .configure_sets(
                self.schedule,
                (
                    SoftFingerSet::Begin
                        .after(PhysicsSet::SyncBackend)
                        .before(PhysicsSet::StepSimulation),
                    SoftFingerSet::End
                        .after(PhysicsSet::StepSimulation)
                        .before(PhysicsSet::Writeback),
                ),
            )
            .add_systems(
                self.schedule,
                (
                    begin_step::<H>.in_set(SoftFingerSet::Begin),
                    end_step.in_set(SoftFingerSet::End),
                ),
            );
    }
}

/// The game's Bevy hooks as Rapier hooks, for the soft contact's own filter.
struct GameHooks<'a, T>(&'a T);

impl<T: BevyPhysicsHooks> PhysicsHooks for GameHooks<'_, T> {
    fn filter_contact_pair(&self, context: &PairFilterContext) -> Option<SolverFlags> {
        self.0
            .filter_contact_pair(PairFilterContextView { raw: context })
    }

    fn filter_intersection_pair(&self, context: &PairFilterContext) -> bool {
        self.0
            .filter_intersection_pair(PairFilterContextView { raw: context })
    }

    fn modify_solver_contacts(&self, context: &mut ContactModificationContext) {
        self.0
            .modify_solver_contacts(ContactModificationContextView { raw: context })
    }
}

/// How many Rapier steps bevy_rapier runs this frame, and their `dt` \[s\],
/// counted as its `step_simulation` counts them.
fn frame_steps(
    mode: TimestepMode,
    time: &Time,
    sim_to_render: &SimulationToRenderTime,
) -> (usize, f32) {
    match mode {
        TimestepMode::Fixed { dt, substeps } => (substeps, dt / substeps as f32),
        TimestepMode::Variable {
            max_dt,
            time_scale,
            substeps,
        } => (
            substeps,
            (time.delta_secs() * time_scale).min(max_dt) / substeps as f32,
        ),
        TimestepMode::Interpolated {
            dt,
            time_scale,
            substeps,
        } => {
            let mut diff = sim_to_render.diff + time.delta_secs();
            let mut n = 0;
            while dt > 0.0 && diff > 0.0 {
                n += 1;
                diff -= dt;
            }
            (n * substeps, dt / substeps as f32 * time_scale)
        }
    }
}

/// bevy_rapier's default context: what a step reads of it.
type ContextItem<'a> = (
    Entity,
    &'a mut RapierContextSimulation,
    &'a mut RapierContextColliders,
    &'a mut RapierRigidBodySet,
    &'a RapierConfiguration,
    &'a SimulationToRenderTime,
);

type FingerItem<'a> = (
    Entity,
    Ref<'a, SoftFinger>,
    Ref<'a, RapierColliderHandle>,
    Option<Ref<'a, CollisionGroups>>,
    Option<Ref<'a, Collider>>,
    Option<Ref<'a, ActiveHooks>>,
    Option<&'a RapierContextEntityLink>,
);

type ObjectItem<'a> = (
    Entity,
    Ref<'a, RapierColliderHandle>,
    Option<Ref<'a, CollisionGroups>>,
    Option<Ref<'a, Collider>>,
    Option<Ref<'a, ActiveHooks>>,
    Option<&'a RapierContextEntityLink>,
);

/// What a registration needs to know of an entity, from either query.
struct Current {
    handle: ColliderHandle,
    finger: Option<rapier_softfinger::SoftFinger>,
    groups: Option<CollisionGroups>,
    /// The component, handle, shape or hooks flags changed since the last frame.
    changed: bool,
    /// The collision groups component changed (perhaps by the plugin).
    groups_changed: bool,
}

fn current_finger(item: FingerItem, ctx: Entity) -> Option<(Entity, Current)> {
    let (e, finger, handle, groups, shape, hooks, link) = item;
    if link.is_some_and(|l| l.0 != ctx) {
        return None;
    }
    let groups_changed = groups.as_ref().is_some_and(|g| g.is_changed());
    let changed = finger.is_changed()
        || handle.is_changed()
        || shape.as_ref().is_some_and(|s| s.is_changed())
        || hooks.as_ref().is_some_and(|h| h.is_changed());
    Some((
        e,
        Current {
            handle: handle.0,
            finger: Some(finger.to_finger()),
            groups: groups.map(|g| *g),
            changed,
            groups_changed,
        },
    ))
}

fn current_object(item: ObjectItem, ctx: Entity) -> Option<(Entity, Current)> {
    let (e, handle, groups, shape, hooks, link) = item;
    if link.is_some_and(|l| l.0 != ctx) {
        return None;
    }
    let groups_changed = groups.as_ref().is_some_and(|g| g.is_changed());
    let changed = handle.is_changed()
        || shape.as_ref().is_some_and(|s| s.is_changed())
        || hooks.as_ref().is_some_and(|h| h.is_changed());
    Some((
        e,
        Current {
            handle: handle.0,
            finger: None,
            groups: groups.map(|g| *g),
            changed,
            groups_changed,
        },
    ))
}

/// The game's own groups of an entity whose component is `current`, given
/// its last registration: what the plugin wrote is not the game's.
fn game_groups(
    current: Option<CollisionGroups>,
    prev: Option<&Registered>,
) -> Option<CollisionGroups> {
    match (current, prev) {
        (Some(c), Some(p)) if c == p.written => p.game_groups,
        (c, _) => c,
    }
}

/// Follows the components (registrations), then begins the soft step.
#[allow(clippy::too_many_arguments)]
fn begin_step<H>(
    mut state: ResMut<SoftFingerState>,
    mut context: Query<ContextItem, With<DefaultRapierContext>>,
    timestep: Res<TimestepMode>,
    time: Res<Time>,
    fingers: Query<FingerItem>,
    objects: Query<ObjectItem, With<SoftObject>>,
    (mut removed_groups, mut removed_hooks): (
        RemovedComponents<CollisionGroups>,
        RemovedComponents<ActiveHooks>,
    ),
    mut commands: Commands,
    mut errors: MessageWriter<SoftRegistrationError>,
    hooks: StaticSystemParam<H>,
) where
    H: 'static + BevyPhysicsHooks,
    for<'w, 's> SystemParamItem<'w, 's, H>: BevyPhysicsHooks,
{
    let Ok((ctx, mut sim, mut colliders, mut bodies, config, sim_to_render)) = context.single_mut()
    else {
        return;
    };
    let state = &mut *state;
    let colliders = &mut colliders.colliders;

    // The current fingers and objects of this context.
    let mut now: HashMap<Entity, Current> = fingers
        .iter()
        .filter_map(|i| current_finger(i, ctx))
        .collect();
    now.extend(objects.iter().filter_map(|i| current_object(i, ctx)));
    for e in removed_groups.read().chain(removed_hooks.read()) {
        if let Some(c) = now.get_mut(&e) {
            c.changed = true;
        }
    }

    // A new length unit re-registers everything, in a pipeline of that unit.
    let unit = sim.integration_parameters.length_unit;
    let new_unit = state.length_unit != Some(unit);

    // Unregister what is gone or changed; keep the records of the changed.
    // The pipeline's events still hold the last step's, already published.
    let seen = state.pipeline.events().len();
    let mut previous: HashMap<Entity, Registered> = HashMap::default();
    let registered: Vec<Entity> = state.registry.entities.keys().copied().collect();
    for e in registered {
        let reg = state.registry.entities[&e];
        let keep = now.get(&e).filter(|c| {
            let role = if c.finger.is_some() {
                Role::Finger
            } else {
                Role::Object
            };
            role == reg.role
                && c.handle == reg.handle
                && !new_unit
                && !c.changed
                && !(c.groups_changed && c.groups != Some(reg.written))
        });
        if keep.is_some() {
            continue;
        }
        state.registry.remove(e, &mut state.pipeline, colliders);
        state.dropped.push(reg.handle);
        if now.contains_key(&e) {
            previous.insert(e, reg);
        } else if let Ok(mut ec) = commands.get_entity(e) {
            // No longer soft: the game's groups go back into its component.
            match reg.game_groups {
                Some(g) => {
                    ec.try_insert(g);
                }
                None => {
                    ec.try_remove::<CollisionGroups>();
                }
            }
        }
    }
    // The events of those removals: the next step clears the pipeline's.
    let ended: Vec<SoftContactEvent> = state.pipeline.events()[seen..]
        .iter()
        .filter_map(|ev| state.entity_event(ev))
        .collect();
    state.pending.extend(ended);
    // The pipeline leaves the bodies of the contacts it ends as they are, and
    // Rapier never saw those pairs: a box asleep in a grip would stay in the
    // air when a finger goes. Wake them, as Rapier wakes the bodies a
    // removed collider touched.
    for ev in &state.pipeline.events()[seen..] {
        let (ContactEvent::Started { finger, object } | ContactEvent::Ended { finger, object }) =
            ev;
        for h in [finger, object] {
            if let Some(parent) = colliders.get(*h).and_then(|c| c.parent()) {
                sim.islands.wake_up(&mut bodies.bodies, parent, true);
            }
        }
    }
    state.rejected.retain(|e| now.contains_key(e));
    if new_unit {
        state.pipeline = state
            .template
            .clone()
            .with_meters_per_unit(1.0 / f64::from(unit));
        state.length_unit = Some(unit);
    }

    // Register what is new, changed or was rejected and changed since.
    let mut order: Vec<(&Entity, &Current)> = now.iter().collect();
    // Registration order fixes the pipeline's order; make it the handles'.
    order.sort_by_key(|(_, c)| c.handle.into_raw_parts());
    for (&e, c) in order {
        if state.registry.entities.contains_key(&e) {
            continue;
        }
        if state.rejected.contains(&e) && !c.changed {
            continue;
        }
        let game = game_groups(c.groups, previous.get(&e));
        match state
            .registry
            .insert(e, c.handle, c.finger, game, &mut state.pipeline, colliders)
        {
            Ok(written) => {
                state.rejected.remove(&e);
                state.dropped.retain(|h| *h != c.handle);
                if c.groups != Some(written) {
                    commands.entity(e).insert(written);
                }
            }
            Err(error) => {
                state.rejected.insert(e);
                errors.write(SoftRegistrationError { entity: e, error });
            }
        }
    }

    // The step: bevy_rapier's steps of this frame as one.
    let (steps, dt) = frame_steps(*timestep, &time, sim_to_render);
    if !config.physics_pipeline_active || steps == 0 || dt <= 0.0 {
        return;
    }
    let sim = &mut *sim;
    let mut params = sim.integration_parameters;
    params.dt = dt * steps as f32;
    params.num_solver_iterations = params.num_solver_iterations.max(1) * steps;
    let user_hooks = hooks.into_inner();
    state.pipeline.begin_step(
        &params,
        config.gravity,
        &mut sim.islands,
        &mut bodies.bodies,
        colliders,
        &GameHooks(&user_hooks),
    );
    state.begun = true;
}

/// Ends the soft step and publishes the contacts with their entities.
fn end_step(
    mut state: ResMut<SoftFingerState>,
    mut context: Query<&mut RapierRigidBodySet, With<DefaultRapierContext>>,
    mut contacts: ResMut<SoftContacts>,
    mut events: MessageWriter<SoftContactEvent>,
) {
    let state = &mut *state;
    if state.begun {
        if let Ok(mut bodies) = context.single_mut() {
            state.pipeline.end_step(&mut bodies.bodies);
        }
        state.begun = false;
        let stepped: Vec<SoftContactEvent> = state
            .pipeline
            .events()
            .iter()
            .filter_map(|ev| state.entity_event(ev))
            .collect();
        state.pending.extend(stepped);
    }
    events.write_batch(state.pending.drain(..));
    for h in state.dropped.drain(..) {
        state.registry.by_handle.remove(&h);
    }
    contacts.contacts.clear();
    let reports = state.pipeline.reports().iter();
    contacts.contacts.extend(reports.filter_map(|r| {
        Some(SoftContact {
            finger: state.registry.by_handle.get(&r.finger).copied()?,
            object: state.registry.by_handle.get(&r.object).copied()?,
            report: *r,
        })
    }));
}
