//! Buffers kept from one draw to the next, so that a renderer drawing the
//! same scene frame after frame allocates nothing in its steady state: the
//! vertices, the set-up triangles and their bins, and each band's winners.
//!
//! A draw [`take`]s a buffer of its own type (its varyings make the type,
//! so the pool is keyed by [`TypeId`]) and [`give`]s it back when done; a
//! buffer keeps its capacity in between. Draws on several threads at once
//! each get their own (a second taker finds none and starts empty).

use std::any::{Any, TypeId};
use std::collections::HashMap;
use std::sync::{Mutex, PoisonError};

type Pool = HashMap<TypeId, Box<dyn Any + Send>>;

static POOL: Mutex<Option<Pool>> = Mutex::new(None);

/// The pooled buffer of type `T`, or a new (empty) one.
pub(super) fn take<T: Default + Send + 'static>() -> T {
    let mut pool = POOL.lock().unwrap_or_else(PoisonError::into_inner);
    let slot = pool.get_or_insert_with(HashMap::new).get_mut(&TypeId::of::<T>());
    slot.and_then(|b| b.downcast_mut::<T>()).map(std::mem::take).unwrap_or_default()
}

/// Returns `buffer` to the pool for the next draw that takes a `T`.
pub(super) fn give<T: Default + Send + 'static>(buffer: T) {
    let mut pool = POOL.lock().unwrap_or_else(PoisonError::into_inner);
    let pool = pool.get_or_insert_with(HashMap::new);
    match pool.get_mut(&TypeId::of::<T>()).and_then(|b| b.downcast_mut::<T>()) {
        Some(slot) => *slot = buffer,
        None => {
            pool.insert(TypeId::of::<T>(), Box::new(buffer));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_given_buffer_comes_back_with_its_capacity() {
        #[derive(Default)]
        struct Marker(Vec<u64>);
        give(Marker(Vec::with_capacity(1000)));
        let again: Marker = take();
        assert!(again.0.capacity() >= 1000);
        let second: Marker = take();
        assert_eq!(second.0.capacity(), 0, "taken once, the pool holds an empty one");
    }
}
