<?xml version="1.0" encoding="UTF-8"?>
<!-- Left out of the directory search (hidden or excluded): an error if linted. -->
<plan name="Left out" format="1">
  <goal name="Mission">
    <dependency ref="Nowhere"/>
  </goal>
</plan>
