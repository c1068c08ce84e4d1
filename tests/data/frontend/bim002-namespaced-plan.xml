<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: the plan language has no namespace; a <plan> in one is not
     the plan element. -->
<plan xmlns="http://example.org/biimaps" name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
