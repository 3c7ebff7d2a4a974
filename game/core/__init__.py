"""The engine core: clock, game objects, world, input, physics, levels, state hash.

Nothing in this package imports OpenGL or pygame.
"""
