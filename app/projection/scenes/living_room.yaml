# The same apartment; the table to set is the living-room table (paper 001, Fig. 16, right column).
# Storage stays in the kitchen, so every trip crosses the doorway.
name: living-room
extends: kitchen
dining_table: living-room-table
