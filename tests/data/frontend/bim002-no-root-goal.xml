<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: definitions alone are not a plan; the root goal is required. -->
<plan name="Survey" format="1">
  <definitions>
    <number name="speed" value="1.5"/>
  </definitions>
</plan>
