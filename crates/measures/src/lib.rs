//! The paper's failure measures: point, object and multi-object errors and gradients (eqs. 1-36).
