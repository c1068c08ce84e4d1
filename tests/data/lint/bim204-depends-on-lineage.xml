<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM204: 'Leg 2' waits for its own parent to complete, but 'Search'
     completes only after its sub-goals; and 'Survey' depends on a goal
     inside itself, which belongs in its condition instead. -->
<plan name="Lineage" format="1">
  <goal name="Mission">
    <goal name="Search">
      <goal name="Leg 1">
        <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
      </goal>
      <goal name="Leg 2">
        <dependency ref="Search"/>
        <operation><waypoint><request><coordinate x="25" y="0"/></request></waypoint></operation>
      </goal>
    </goal>
    <goal name="Survey">
      <dependency ref="Photo"/>
      <goal name="Photo"><operation><camera/></operation></goal>
    </goal>
  </goal>
</plan>
