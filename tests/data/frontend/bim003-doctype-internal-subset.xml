<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plan [
  <!ENTITY speed "1.5">
]>
<plan name="Survey" format="1">
  <definitions><number name="speed" value="&speed;"/></definitions>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
