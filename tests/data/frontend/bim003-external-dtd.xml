<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plan SYSTEM "http://127.0.0.1:9/biimaps.dtd">
<!-- BIM003: an external DTD is refused before anything is fetched. -->
<plan name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
