<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types of the simulated city (deploy/sim/build_city_net.py draws one per edge). -->
<types>
    <type id="arterial" priority="3" numLanes="2" speed="16.67"/>
    <type id="local" priority="1" numLanes="1" speed="11.11"/>
</types>
