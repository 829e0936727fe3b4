# water/
