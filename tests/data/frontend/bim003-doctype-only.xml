<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plan>
<!-- BIM003: even a DOCTYPE that declares nothing is refused: plans have
     no DTD. -->
<plan name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
