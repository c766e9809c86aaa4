<html><body><p>not a robot</p></body></html>
