//! Failure models giving each joint's error q̃_i(q) and its gradient: locked, free-swinging, calibration.
