"""One router per ``/v1`` resource."""
