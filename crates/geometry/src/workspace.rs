//! The fixed workspace every scene shares: the table and the square footprint objects are
//! dropped over (world frame, metres). The simulator builds it; planners and pictures read it.

/// Centre of the drop footprint on the table (world x, y), metres.
pub const FOOTPRINT_CENTRE: [f64; 2] = [0.5, 0.0];

/// Half side of the square drop footprint, metres (0.3 m x 0.3 m).
pub const FOOTPRINT_HALF: f64 = 0.15;

/// Table top height (world z), metres.
pub const TABLE_HEIGHT: f64 = 0.0;

/// The table's extent in x and y (an object outside it, or below its top, fell off).
pub const TABLE_X: (f64, f64) = (-0.1, 1.0);

/// See [`TABLE_X`].
pub const TABLE_Y: (f64, f64) = (-0.6, 0.6);
