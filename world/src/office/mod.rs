//! The office world: a floor of rooms, corridors and doors, couriers, parcels and people.
