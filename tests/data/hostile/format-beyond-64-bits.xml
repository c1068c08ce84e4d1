<?xml version="1.0" encoding="UTF-8"?>
<!-- A format number beyond 64 bits is not format 1. -->
<plan name="Huge format" format="18446744073709551617">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
