# Activates a component nobody registered or declared.
component: BadUnknownComponent
initial: A
states:
  A:
    activate:
      NoSuchThing: {}
