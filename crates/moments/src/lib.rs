//! Interest parameters m, h, I of objects attached to links (paper eqs. 5, 8-13).
