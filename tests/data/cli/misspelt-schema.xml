<?xml version="1.0" encoding="UTF-8"?>
<!-- Misspelt schema names: each BIM002 suggests the allowed name. -->
<plan name="Misspelt" format="1">
  <goal nmae="Mission">
    <opertion><surface/></opertion>
  </goal>
</plan>
