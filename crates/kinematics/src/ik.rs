//! Damped least-squares inverse kinematics (to be written).
