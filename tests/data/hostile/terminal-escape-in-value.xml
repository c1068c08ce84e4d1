<?xml version="1.1"?>
<!-- ESC and BEL by character reference, quoted back by the schema
     validator and by the text rule: escaped in every message. -->
<plan name="p" format="1">
  <goal name="y&#x1B;]0;owned&#x07;" id="7&#x1B;[2J"/>
</plan>
