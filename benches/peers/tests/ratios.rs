//! `Ratios::of`, the statistic of the paired samples, against values worked by hand.

use faultline_peers::Ratios;

#[test]
fn ratios_are_the_median_and_range_of_the_pairs() {
    let r = Ratios::of(&[5.5, 1.25, 30.0, 5.0, 4.75]);
    assert_eq!((r.median, r.min, r.max, r.pairs), (5.0, 1.25, 30.0, 5));
    // an even count takes the upper middle, as `Stats::pooled` does for the medians
    let r = Ratios::of(&[2.0, 1.0, 4.0, 3.0]);
    assert_eq!((r.median, r.min, r.max), (3.0, 1.0, 4.0));
}

#[test]
fn no_pairs_give_nan_statistics() {
    let r = Ratios::of(&[]);
    assert!(r.median.is_nan() && r.min.is_nan() && r.max.is_nan());
    assert_eq!(r.pairs, 0);
}
