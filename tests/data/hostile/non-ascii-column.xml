<?xml version="1.0" encoding="UTF-8"?>
<plan name="Loch Earn — 🌊" format="1">
  <goal name="Mission"><goal name="Délphis 🤖 — ü"><dependency ref="Näre"/><operation><surface/></operation></goal></goal>
</plan>
