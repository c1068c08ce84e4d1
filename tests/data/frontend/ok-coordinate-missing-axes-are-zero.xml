<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: a coordinate by value may leave out axes; missing ones are 0,
     so this waypoint goes to (0, 20, 0). -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <operation>
      <waypoint><request><coordinate y="20"/></request></waypoint>
    </operation>
  </goal>
</plan>
