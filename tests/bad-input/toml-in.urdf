name = "not xml"
[[link]]
a = 1.0
