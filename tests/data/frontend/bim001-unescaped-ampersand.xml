<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM001: a bare '&' in an attribute value must be written '&amp;'. -->
<plan name="Search & Rescue" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
