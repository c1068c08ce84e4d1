<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM001: an entity reference with no declaration (and declarations are
     forbidden anyway, BIM003) is not well-formed. -->
<plan name="Survey &version;" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
