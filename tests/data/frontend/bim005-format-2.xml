<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM005: this biimaps reads format 1 only. -->
<plan name="Survey" format="2">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
