"""Load test of the real server on loopback with wrk (``make load``, ``make load-long``)."""
