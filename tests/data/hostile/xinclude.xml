<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM002: XInclude is not processed; an xi:include is just an element
     the plan language does not have. -->
<plan xmlns:xi="http://www.w3.org/2001/XInclude" name="Survey" format="1">
  <goal name="Mission">
    <xi:include href="file:///etc/passwd" parse="text"/>
    <operation><surface/></operation>
  </goal>
</plan>
