<!-- More goals than `biimaps render` with max-nodes 8 draws: folded at depth 1. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Area A">
      <goal name="A1"><operation><waypoint><request><coordinate x="0" y="0"/></request></waypoint></operation></goal>
      <goal name="A2"><operation><waypoint><request><coordinate x="0" y="50"/></request></waypoint></operation></goal>
    </goal>
    <goal name="Area B">
      <goal name="B1"><operation><waypoint><request><coordinate x="50" y="0"/></request></waypoint></operation></goal>
      <goal name="B2"><operation><waypoint><request><coordinate x="50" y="50"/></request></waypoint></operation></goal>
    </goal>
    <goal name="Area C">
      <goal name="C1"><operation><waypoint><request><coordinate x="100" y="0"/></request></waypoint></operation></goal>
      <goal name="C2"><operation><waypoint><request><coordinate x="100" y="50"/></request></waypoint></operation></goal>
    </goal>
  </goal>
</plan>
